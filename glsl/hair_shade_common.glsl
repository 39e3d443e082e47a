// GLSL only: what both shading fragment shaders share, the fragment's fibre, frame and view direction.
#ifndef HAIR_SHADE_COMMON_GLSL
#define HAIR_SHADE_COMMON_GLSL
#include "hair_buffers.glsl"
#include "hs_tables_gl.glsl"
#include "hs_shading.glsl"

in vec3 v_world;
in vec3 v_tangent;
flat in int v_strand;
layout(location = 0) out vec4 o_radiance;

uniform HsFiber u_fiber;   // the scene's parameters, radians
uniform vec3 u_lobe_gains; // R, TT, TRT

HsFiber hs_fragment_fiber() { return hs_strand_fiber(u_fiber, hs_strands[v_strand].modifiers); }
HsFrame hs_fragment_frame() { return hs_fiber_frame(v_tangent, hs_strands[v_strand].major_axis.xyz); }
vec3 hs_fragment_wo() {
    return u_orthographic == 1 ? -u_camera_forward : normalize(u_camera_position - v_world);
}

#endif
