// GLSL only: the radiance leaving a hair sample towards the eye, by the method the program was built
// for (HS_REFERENCE defined: the exact model over a slice of environment directions; else xu).
#ifndef HAIR_RADIANCE_GLSL
#define HAIR_RADIANCE_GLSL
#include "hair_buffers.glsl"
#include "hs_tables_gl.glsl"
#include "hs_shading.glsl"

uniform HsFiber u_fiber;   // the scene's parameters, radians
uniform vec3 u_lobe_gains; // R, TT, TRT

HsFiber hs_fiber_of(int strand) { return hs_strand_fiber(u_fiber, hs_strands[strand].modifiers); }
HsFrame hs_frame_of(int strand, vec3 tangent) { return hs_fiber_frame(tangent, hs_strands[strand].major_axis.xyz); }
vec3 hs_view_direction(vec3 world) {
    return u_orthographic == 1 ? -u_camera_forward : normalize(u_camera_position - world);
}

#ifdef HS_REFERENCE
struct HsGpuDirection {
    vec4 direction; // unit, world
    vec4 radiance;  // RGB radiance x solid angle
};
layout(std430, binding = 4) readonly buffer HsDirections { HsGpuDirection hs_directions[]; };
uniform int u_direction_first;
uniform int u_direction_count;

// sum over this pass's directions of L dw S cos theta_i   DESIGN §3
vec3 hs_hair_radiance(HsFiber f, HsFrame fr, vec3 wo) {
    vec3 sum = vec3(0.0);
    for (int k = u_direction_first; k < u_direction_first + u_direction_count; ++k) {
        HsGpuDirection d = hs_directions[k];
        sum += hs_shade_direction_exact(f, fr, wo, d.direction.xyz, d.radiance.rgb, u_lobe_gains);
    }
    return sum;
}
#else
struct HsGpuLight {
    vec4 xi_lambda; // unit direction (world), bandwidth lambda
    vec4 radiance;  // RGB amplitude L_j
};
layout(std430, binding = 3) readonly buffer HsLights { HsGpuLight hs_lights[]; };
uniform int u_light_first; // this pass's slice of the lights (the renderer keeps it within llvmpipe's loop limit)
uniform int u_light_count;
uniform int u_quadrature_intervals; // m of seed §3.2

// sum over this pass's SRBF lights of L_j I(wo; xi_j, lambda_j)   seed §3
vec3 hs_hair_radiance(HsFiber f, HsFrame fr, vec3 wo) {
    vec3 sum = vec3(0.0);
    for (int j = u_light_first; j < u_light_first + u_light_count; ++j) {
        HsGpuLight l = hs_lights[j];
        sum += hs_shade_srbf_xu(f, fr, wo, l.xi_lambda.xyz, l.xi_lambda.w, l.radiance.rgb, u_lobe_gains,
                                u_quadrature_intervals);
    }
    return sum;
}
#endif

#endif
