// GLSL only: the radiance leaving a hair sample towards the eye, by the method the program was built
// for (HS_REFERENCE defined: the exact model over a slice of environment directions; HS_DIRECTIONAL,
// HS_KAJIYA_KAY: the baselines of glsl/hs_baselines.glsl under the SRBF lights; else xu or the table).
#ifndef HAIR_RADIANCE_GLSL
#define HAIR_RADIANCE_GLSL
#include "hs_bindings.glsl"
#include "hair_buffers.glsl"
#include "hs_tables_gl.glsl"
#include "hs_shading.glsl"
#include "hs_density_gl.glsl"
#include "hs_srbf.glsl"
#include "hs_display.glsl"
#if defined(HS_DIRECTIONAL) || defined(HS_KAJIYA_KAY)
#include "hs_baselines.glsl"
#endif

// the scene's parameters, radians: one std140 block (gpu::FiberBlock in engine/render/gpu_layout.h)
layout(std140, binding = HS_BINDING_FIBER) uniform HsFiberBlock { HsFiber u_fiber; };
uniform vec3 u_lobe_gains; // R, TT, TRT
uniform vec3 u_head_albedo; // the head's linear RGB albedo (Lambertian)
uniform int u_shadows;     // 1: self-shadowing (Ren et al. 2010's effective transmittance)
uniform int u_view;        // 0: the shaded hair; 1: the transmittance alone (light-power weighted mean)
uniform float u_inverse_power; // view 1: 1 / (sum of the lights' (or directions') luminance power)

HsFiber hs_fiber_of(int strand) { return hs_strand_fiber(u_fiber, hs_strands[strand].modifiers); }
// The fibre at `point` along the strand (its point index, fractional; the visibility's position w): the strand's
// modifiers times the points' interpolated (hs_modifiers_along, which the CPU's modifiers_along calls too).
HsFiber hs_fiber_at(int strand, float point) {
    int n = hs_points.length();
    float c = max(point, 0.0);
    int i = min(int(hs_strands[strand].major_axis.w) + int(floor(c)), n - 1);
    float t = c - floor(c);
    // the strand's last point (or a sample just past it, outside its ribbon) has no next one
    int j = (i + 1 < n && int(hs_points[i + 1].tangent_strand.w) == strand) ? i + 1 : i;
    vec4 a = hs_point_modifiers[i], b = hs_point_modifiers[j];
    return hs_strand_fiber(u_fiber, hs_modifiers_along(hs_strands[strand].modifiers, a, b, t));
}
HsFrame hs_frame_of(int strand, vec3 tangent) { return hs_fiber_frame(tangent, hs_strands[strand].major_axis.xyz); }
vec3 hs_view_direction(vec3 world) {
    return u_orthographic == 1 ? -u_camera_forward : normalize(u_camera_position - world);
}

#ifdef HS_REFERENCE
struct HsGpuDirection {
    vec4 direction; // unit, world
    vec4 radiance;  // RGB radiance x solid angle
};
layout(std430, binding = HS_BINDING_DIRECTIONS) readonly buffer HsDirections { HsGpuDirection hs_directions[]; };
uniform int u_direction_first;
uniform int u_direction_count;

uniform vec3 u_density_origin; // the density pyramid (hs_density) and sigma of T = exp(-sigma tau)
uniform float u_density_voxel;
uniform float u_extinction;

// sum over this pass's directions of L dw S cos theta_i, each shadowed by its thin-ray transmittance
// T(x, w) = exp(-sigma tau) when self-shadowing is on   DESIGN §3, Ren et al. 2010 §4
vec3 hs_hair_radiance(HsFiber f, HsFrame fr, vec3 wo, vec3 world) {
    vec3 sum = vec3(0.0);
    HsDensityGrid g = hs_density_grid(u_density_origin, u_density_voxel);
    for (int k = u_direction_first; k < u_direction_first + u_direction_count; ++k) {
        HsGpuDirection d = hs_directions[k];
        float t = u_shadows == 1 ? hs_transmittance(g, world, d.direction.xyz, 0.0, u_extinction, HS_SHADOW_MAX_STEPS) : 1.0;
        if (u_view == 1)
            sum += vec3(t * hs_luminance(d.radiance.rgb) * u_inverse_power);
        else
            sum += t * hs_shade_direction_exact(f, fr, wo, d.direction.xyz, d.radiance.rgb, u_lobe_gains);
    }
    return sum;
}

// The head (Lambertian, albedo u_head_albedo) by the same directions: sum of L dw max(0, n.w) albedo / pi, each
// shadowed by its thin-ray transmittance from a point 1.5 density voxels out along the normal (the voxels at
// the surface are the head's own, opaque). The exact version of xu's hs_srbf_cosine below.
vec3 hs_head_radiance(vec3 n, vec3 world) {
    vec3 sum = vec3(0.0);
    HsDensityGrid g = hs_density_grid(u_density_origin, u_density_voxel);
    vec3 lifted = world + n * (1.5 * u_density_voxel);
    for (int k = u_direction_first; k < u_direction_first + u_direction_count; ++k) {
        HsGpuDirection d = hs_directions[k];
        float c = max(dot(n, d.direction.xyz), 0.0);
        float t = u_shadows == 1 && c > 0.0 ? hs_transmittance(g, lifted, d.direction.xyz, 0.0, u_extinction, HS_SHADOW_MAX_STEPS) : 1.0;
        if (u_view == 1)
            sum += vec3(t * hs_luminance(d.radiance.rgb) * u_inverse_power);
        else
            sum += (t * c) * d.radiance.rgb;
    }
    return u_view == 1 ? sum : sum * u_head_albedo / HS_PI;
}
#else
#ifdef HS_DUAL
#include "hs_dual_scattering_gl.glsl"
#endif
#ifdef HS_TABLE
#include "hs_conv_table_gl.glsl"
// The table holds circular fibres with the scene's uniform parameters (seed §2): a painted strand (its
// sigma_a or beta_R scaled) or an eccentric fibre is shaded by xu in the same pass.
bool hs_table_holds(HsFiber f) {
    return f.eccentricity == 1.0 && f.beta_R == u_fiber.beta_R && f.sigma_a == u_fiber.sigma_a;
}
#endif
struct HsGpuLight {
    vec4 xi_lambda; // unit direction (world), bandwidth lambda
    vec4 radiance;  // RGB amplitude L_j
};
layout(std430, binding = HS_BINDING_LIGHTS) readonly buffer HsLights { HsGpuLight hs_lights[]; };
uniform int u_light_first; // this pass's slice of the lights (the renderer keeps it within llvmpipe's loop limit)
uniform int u_light_count;
uniform int u_quadrature_intervals; // m of seed §3.2
#ifndef HS_XU_M
#define HS_XU_M u_quadrature_intervals
#endif

// The effective transmittance of every light at the grid's voxel centres (engine/hair/transmittance.h):
// a 3D texture of four lights a texel (RGBA), light j in z block j / 4; GL_LINEAR, clamped to the edge
// in x and y and by hand within its block in z, so no block bleeds into the next.
layout(binding = HS_UNIT_TRANSMITTANCE) uniform sampler3D u_transmittance;
uniform vec3 u_grid_origin;
uniform vec3 u_grid_dims;
uniform float u_grid_voxel;
uniform int u_grid_blocks;

float hs_light_transmittance(vec3 world, int j) {
    vec3 uvw = hs_grid_uvw(world, u_grid_origin, u_grid_dims, u_grid_voxel);
    float z = clamp(uvw.z, 0.5 / u_grid_dims.z, 1.0 - 0.5 / u_grid_dims.z);
    return texture(u_transmittance, vec3(uvw.xy, (float(j / 4) + z) / float(u_grid_blocks)))[j & 3];
}

#ifdef HS_DUAL
uniform float u_extinction; // sigma of T = exp(-sigma tau): the fibres crossed towards a light from its T
// 1, or 1/2 with shading.energy_conserving: the term's lobes g(theta_h) have unit area in theta_h as the
// seed's M_p (area 2 over theta_i) and halve with it; its attenuations (N_p's energies) do not change
uniform float u_dual_gain;

// Dual scattering of one light whose effective transmittance (direct fraction) is t: n fibres crossed
// towards it from t, none without self-shadowing (then T_f = t = 1 and only the local term remains).
vec3 hs_dual_light(HsFiber f, HsFrame fr, vec3 wo, HsGpuLight l, float t) {
    float n = u_shadows == 1 ? hs_ds_crossings(t, u_extinction) : 0.0;
    return u_dual_gain * hs_shade_srbf_dual(f, fr, wo, l.xi_lambda.xyz, l.xi_lambda.w, l.radiance.rgb, t, n);
}
#endif

// sum over this pass's SRBF lights of L_j I(wo; xi_j, lambda_j), each times its effective transmittance
// T~(x, xi_j, lambda_j) when self-shadowing is on   seed §3, Ren et al. 2010 §4; plus each light's dual
// scattering in programs built with HS_DUAL (shading.multiple_scattering; Zinke et al. 2008, after the
// single-scattering lobes)
vec3 hs_hair_radiance(HsFiber f, HsFrame fr, vec3 wo, vec3 world) {
    vec3 sum = vec3(0.0);
    int last = u_light_first + u_light_count;
#ifdef HS_TABLE
    // Strands the table holds take this loop, the others (painted, eccentric) xu's below, compiled in only
    // (HS_TABLE_XU) for frames that have such strands: llvmpipe runs both sides of a divergent if under a
    // mask, and xu's code in the program, even where no lane enters it, made the table's shading about
    // 2.5x slower (scripts/reports/convolution_table.md).
    bool table = u_view == 1 || hs_table_holds(f);
    vec3 wo_fibre = hs_to_fiber(fr, wo);
    for (int j = u_light_first; j < (table ? last : u_light_first); ++j) {
        HsGpuLight l = hs_lights[j];
        float t = u_shadows == 1 ? hs_light_transmittance(world, j) : 1.0;
        if (u_view == 1)
            sum += vec3(t * hs_luminance(l.radiance.rgb) * hs_srbf_integral(l.xi_lambda.w) * u_inverse_power);
        else {
            sum += t * hs_shade_srbf_table(wo_fibre, hs_to_fiber(fr, l.xi_lambda.xyz), l.xi_lambda.w,
                                           l.radiance.rgb, u_lobe_gains);
#ifdef HS_DUAL
            sum += hs_dual_light(f, fr, wo, l, t);
#endif
        }
    }
    if (table) last = u_light_first;
#endif
#if !defined(HS_TABLE) || defined(HS_TABLE_XU)
    for (int j = u_light_first; j < last; ++j) {
        HsGpuLight l = hs_lights[j];
        float t = u_shadows == 1 ? hs_light_transmittance(world, j) : 1.0;
        if (u_view == 1)
            sum += vec3(t * hs_luminance(l.radiance.rgb) * hs_srbf_integral(l.xi_lambda.w) * u_inverse_power);
        else {
#if defined(HS_DIRECTIONAL)
            sum += t * hs_shade_srbf_directional(f, fr, wo, l.xi_lambda.xyz, l.xi_lambda.w, l.radiance.rgb, u_lobe_gains);
#elif defined(HS_KAJIYA_KAY)
            sum += t * hs_shade_srbf_kajiya_kay(f, fr, wo, l.xi_lambda.xyz, l.xi_lambda.w, l.radiance.rgb, u_lobe_gains);
#elif defined(HS_XU_IMPROVED)
            sum += t * hs_shade_srbf_xu_improved(f, fr, wo, l.xi_lambda.xyz, l.xi_lambda.w, l.radiance.rgb, u_lobe_gains);
#else
            sum += t * hs_shade_srbf_xu(f, fr, wo, l.xi_lambda.xyz, l.xi_lambda.w, l.radiance.rgb, u_lobe_gains, HS_XU_M);
#endif
#ifdef HS_DUAL
            sum += hs_dual_light(f, fr, wo, l, t);
#endif
        }
    }
#endif
    return sum;
}

// The head's effective transmittance of light j: the grid's, 1.5 grid voxels out along the normal (the voxels
// at the surface hold the head's own, opaque), 1 outside the grid (nothing there to shadow it).
float hs_head_transmittance(vec3 lifted, int j) {
    vec3 uvw = hs_grid_uvw(lifted, u_grid_origin, u_grid_dims, u_grid_voxel);
    if (any(lessThan(uvw, vec3(0.0))) || any(greaterThan(uvw, vec3(1.0)))) return 1.0;
    return hs_light_transmittance(lifted, j);
}

// The head (Lambertian, albedo u_head_albedo) under this pass's SRBF lights, for xu and table alike:
// sum of L_j T~_j albedo / pi E(n.xi_j, lambda_j), E the SRBF's clamped-cosine integral (hs_srbf_cosine).
vec3 hs_head_radiance(vec3 n, vec3 world) {
    vec3 sum = vec3(0.0);
    vec3 lifted = world + n * (1.5 * u_grid_voxel);
    for (int j = u_light_first; j < u_light_first + u_light_count; ++j) {
        HsGpuLight l = hs_lights[j];
        float t = u_shadows == 1 ? hs_head_transmittance(lifted, j) : 1.0;
        if (u_view == 1)
            sum += vec3(t * hs_luminance(l.radiance.rgb) * hs_srbf_integral(l.xi_lambda.w) * u_inverse_power);
        else
            sum += (t * hs_srbf_cosine(dot(n, l.xi_lambda.xyz), l.xi_lambda.w)) * l.radiance.rgb;
    }
    return u_view == 1 ? sum : sum * u_head_albedo / HS_PI;
}
#endif

#endif
