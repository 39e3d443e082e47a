// The two cheap baselines engines use under SRBF lights (issue 16): a light as a directional light of its power
// through the exact S, and Kajiya & Kay's tangent model; shaders and the CPU mirror alike.
#ifndef HS_BASELINES_GLSL
#define HS_BASELINES_GLSL
#include "hs_srbf.glsl"
#include "hs_shading.glsl"

// Method `directional`: the SRBF light G(w; xi, lambda) of amplitude L as a directional light of its power
// L integral G dw (hs_srbf_integral) from its centre xi, through the exact S (hs_marschner, the reference's):
// L |G| S(xi, wo) cos theta_xi. Xu's convolution I(wo; xi, lambda) tends to it as lambda -> 0.
vec3 hs_shade_srbf_directional(HsFiber f, HsFrame fr, vec3 wo_world, vec3 xi_world, float lambda, vec3 L, vec3 gains) {
    return hs_shade_direction_exact(f, fr, wo_world, xi_world, L * hs_srbf_integral(lambda), gains);
}

// Method `kajiya-kay`: Kajiya & Kay 1989's tangent model with Scheuermann 2004's two shifted highlights, its
// constants from the fibre's parameters (the mapping of docs/rendering.md), each light directional from xi with its
// power, its highlights widened by the light's width. With theta the longitudinal angles of the fibre frame:
//   S = E_TT / pi^2                                               (diffuse: sin(T, L) once times cos theta_i)
//     + sum over p = R, TRT of E_p / (2 pi) sqrt(2 n_p / pi) / a(n_p) max(0, cos(theta_i + theta_o - 2 alpha_p))^n_p
// with F0 = ((eta - 1) / (eta + 1))^2, T = exp(-2 sigma_a) (a crossing through the fibre's centre, sigma_a per unit
// radius): E_R = F0 (white), E_TT = (1 - F0)^2 T, E_TRT = (1 - F0)^2 F0 T^2; the exponent n_p = max(1, 1 / (4 s_p^2)),
// s_p^2 = beta_p^2 + lambda^2 / 8 (cos^n(2x) ~ exp(-2 n x^2): a Gaussian of standard deviation s_p in theta_h,
// which the light's own width lambda / sqrt(2) in theta_i widens by half), the factor sqrt(2 n / pi) / a(n) its unit
// area in theta_h, as Marschner's M_p has (a(n) = 1 - 1/(4n) + 1/(32n^2): the integral of cos^n is sqrt(2 pi / n) a(n)
// to 2e-5 for n >= 10, 2% at n = 1). Gains: R, TT (the diffuse term), TRT.
vec3 hs_kajiya_kay_lobes(HsFiber f, vec3 wi, vec3 wo, float lambda, vec3 gains) {
    float f0 = hs_sqr((f.eta - 1.0f) / (f.eta + 1.0f));
    vec3 t = exp(-2.0f * f.sigma_a);
    float in_out = hs_theta(wi) + hs_theta(wo);
    vec3 sum = gains.y * (1.0f - f0) * (1.0f - f0) * t / (HS_PI * HS_PI);
    for (int p = 0; p < 3; p += 2) {
        float s2 = hs_sqr(hs_lobe_beta(f, p)) + lambda * lambda / 8.0f;
        float n = max(1.0f / (4.0f * s2), 1.0f); // no wider than cos (lights wider than lambda 1.2 - 1.4)
        float c = max(cos(in_out - 2.0f * hs_lobe_alpha(f, p)), 0.0f);
        float area = 1.0f - 0.25f / n + 0.03125f / (n * n); // integral of cos^n over its period / sqrt(2 pi / n)
        float lobe = sqrt(2.0f * n / HS_PI) / area * pow(c, n) / HS_TWO_PI;
        vec3 energy = p == 0 ? vec3(f0) : (1.0f - f0) * (1.0f - f0) * f0 * t * t;
        sum += (p == 0 ? gains.x : gains.z) * lobe * energy;
    }
    return sum;
}

// Radiance from one SRBF light by Kajiya-Kay: L |G| S_KK(xi, wo) cos theta_xi.
vec3 hs_shade_srbf_kajiya_kay(HsFiber f, HsFrame fr, vec3 wo_world, vec3 xi_world, float lambda, vec3 L, vec3 gains) {
    vec3 wi = hs_to_fiber(fr, xi_world);
    float cos_i = hs_safe_sqrt(1.0f - wi.x * wi.x);
    return L * (hs_srbf_integral(lambda) * cos_i) * hs_kajiya_kay_lobes(f, wi, hs_to_fiber(fr, wo_world), lambda, gains);
}

#endif
