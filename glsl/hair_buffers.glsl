// GLSL only: the storage buffers and uniforms of the hair passes (layouts mirrored in engine/render/gpu_layout.h).
#ifndef HAIR_BUFFERS_GLSL
#define HAIR_BUFFERS_GLSL
#include "hs_bindings.glsl"

struct HsGpuPoint {
    vec4 position_radius; // world position, fibre radius (world units)
    vec4 tangent_strand;  // unit tangent root -> tip, strand index (exact as float below 2^24)
};
layout(std430, binding = HS_BINDING_POINTS) readonly buffer HsPoints { HsGpuPoint hs_points[]; };

struct HsGpuStrand {
    vec4 modifiers;  // sigma_a scale (rgb), beta_R scale: hs_strand_fiber
    vec4 major_axis; // xyz: the cross-section's major axis (phi = 0), world; w: the strand's first point
};
layout(std430, binding = HS_BINDING_STRANDS) readonly buffer HsStrands { HsGpuStrand hs_strands[]; };

// one a point (StrandSet::point_modifiers, 1 where none): sigma_a scale (rgb), beta_R scale, times the strand's
layout(std430, binding = HS_BINDING_POINT_MODIFIERS) readonly buffer HsPointModifiers { vec4 hs_point_modifiers[]; };

uniform mat4 u_view_projection;
uniform vec3 u_camera_position;
uniform vec3 u_camera_forward;
uniform int u_orthographic;   // 1: every view ray is u_camera_forward
uniform float u_width_scale;  // ribbon half-width = radius x this

#endif
