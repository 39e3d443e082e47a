// Per-fragment shading shared by the shaders and the CPU mirror: the fibre frame, per-strand parameters,
// one SRBF light by Xu's method and one environment direction by the exact model.
#ifndef HS_SHADING_GLSL
#define HS_SHADING_GLSL
#include "hs_xu.glsl"
#include "hs_xu_improved.glsl"

// World axes of the fibre frame of DESIGN §3: u the tangent (+x), v the cross-section's major axis
// (phi = 0, +y) and w = u x v (+z).
struct HsFrame {
    vec3 u;
    vec3 v;
    vec3 w;
};

// The frame at a fragment: the interpolated tangent, and the strand's major axis made orthogonal to it
// (any perpendicular when the axis is parallel to the tangent).
HsFrame hs_fiber_frame(vec3 tangent, vec3 major_axis) {
    HsFrame fr;
    fr.u = normalize(tangent);
    vec3 m = major_axis - dot(major_axis, fr.u) * fr.u;
    if (dot(m, m) < 1e-8f) {
        vec3 other = abs(fr.u.x) < 0.9f ? vec3(1.0f, 0.0f, 0.0f) : vec3(0.0f, 1.0f, 0.0f);
        m = other - dot(other, fr.u) * fr.u;
    }
    fr.v = normalize(m);
    fr.w = cross(fr.u, fr.v);
    return fr;
}

vec3 hs_to_fiber(HsFrame fr, vec3 d) { return vec3(dot(d, fr.u), dot(d, fr.v), dot(d, fr.w)); }

// A strand's parameters: the scene's, with sigma_a scaled per channel by modifiers.xyz and beta_R by
// modifiers.w (what painting edits; Xu et al. 2011 §5).
HsFiber hs_strand_fiber(HsFiber scene, vec4 modifiers) {
    HsFiber f = scene;
    f.sigma_a = scene.sigma_a * vec3(modifiers.x, modifiers.y, modifiers.z);
    f.beta_R = scene.beta_R * modifiers.w;
    return f;
}

// The modifiers at a fraction t of the way from a segment's point a to its point b: the strand's times the points'
// interpolated (exactly the strand's between unpainted points). The shading and the path tracer both use it.
vec4 hs_modifiers_along(vec4 strand, vec4 a, vec4 b, float t) { return strand * (a + (b - a) * t); }

// Lobes weighted by per-lobe gains (R, TT, TRT), for lobe switches and debug views.
vec3 hs_weighted_lobes(HsLobes l, vec3 gains) { return gains.x * l.R + gains.y * l.TT + gains.z * l.TRT; }

// Radiance from one Gaussian SRBF light of amplitude L: L I(wo; xi, lambda)   seed §3
// A lobe whose gain is 0 is not evaluated (debug views, and the per-lobe cost in benchmarks).
vec3 hs_shade_srbf_xu(HsFiber f, HsFrame fr, vec3 wo_world, vec3 xi_world, float lambda, vec3 L, vec3 gains, int m) {
    HsXuGeometry geo = hs_xu_geometry(hs_to_fiber(fr, wo_world), hs_to_fiber(fr, xi_world), lambda);
    vec3 sum = vec3(0.0f);
    if (gains.x > 0.0f) sum += gains.x * hs_xu_lobe(0, f, geo, m);
    if (gains.y > 0.0f) sum += gains.y * hs_xu_lobe(1, f, geo, m);
    if (gains.z > 0.0f) sum += gains.z * hs_xu_lobe(2, f, geo, m);
    return L * sum;
}

// The same by xu's improved variant (glsl/hs_xu_improved.glsl; issue 14 §2), which has no m.
vec3 hs_shade_srbf_xu_improved(HsFiber f, HsFrame fr, vec3 wo_world, vec3 xi_world, float lambda, vec3 L, vec3 gains) {
    HsXuGeometry geo = hs_xu_geometry(hs_to_fiber(fr, wo_world), hs_to_fiber(fr, xi_world), lambda);
    vec3 sum = vec3(0.0f);
    if (gains.x > 0.0f) sum += gains.x * hs_xu_lobe_improved(0, f, geo);
    if (gains.y > 0.0f) sum += gains.y * hs_xu_lobe_improved(1, f, geo);
    if (gains.z > 0.0f) sum += gains.z * hs_xu_lobe_improved(2, f, geo);
    return L * sum;
}

// Radiance from one environment direction carrying L d_omega: L S(wi, wo) cos theta_i d_omega   DESIGN §3
vec3 hs_shade_direction_exact(HsFiber f, HsFrame fr, vec3 wo_world, vec3 wi_world, vec3 L_domega, vec3 gains) {
    vec3 wi = hs_to_fiber(fr, wi_world);
    float cos_i = hs_safe_sqrt(1.0f - wi.x * wi.x);
    return L_domega * (cos_i * hs_weighted_lobes(hs_marschner(wi, hs_to_fiber(fr, wo_world), f), gains));
}

#endif
