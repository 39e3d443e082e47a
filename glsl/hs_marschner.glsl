// The exact Marschner et al. 2003 fibre scattering function S = sum_p M_p N_p / cos^2 theta_d (DESIGN §3).
#ifndef HS_MARSCHNER_GLSL
#define HS_MARSCHNER_GLSL
#include "hs_fresnel.glsl"

// Scattering parameters in radians (DESIGN §3 names; degrees live only at the interfaces).
struct HsFiber {
    float eta;
    float alpha_R;
    float beta_R;
    vec3 sigma_a;
    float eccentricity;
    float w_c;
    float delta_eta;
    float k_G;
    float delta_h_M;
};

struct HsLobes {
    vec3 R;
    vec3 TT;
    vec3 TRT;
};

// theta from the normal plane and azimuth about the tangent u = +x   DESIGN §3
float hs_theta(vec3 w) { return hs_safe_asin(w.x); }
float hs_phi(vec3 w) { return (w.y == 0.0f && w.z == 0.0f) ? 0.0f : atan(w.z, w.y); }

// Lobe shift alpha_p and width beta_p: R, TT, TRT = p 0, 1, 2   DESIGN §3
float hs_lobe_alpha(HsFiber f, int p) { return p == 0 ? f.alpha_R : (p == 1 ? -0.5f : -1.5f) * f.alpha_R; }
float hs_lobe_beta(HsFiber f, int p) { return p == 0 ? f.beta_R : (p == 1 ? 0.5f : 2.0f) * f.beta_R; }

// M_p: unit-area Gaussian in theta_h, mean alpha, standard deviation beta   DESIGN §3
float hs_longitudinal(float theta_h, float alpha, float beta) {
    return exp(-0.5f * hs_sqr((theta_h - alpha) / beta)) / (HS_SQRT_TWO_PI * beta);
}

// psi_p(h) = phi(p, h) - p pi = 2 p gamma_t - 2 gamma_i (exact, not the cubic)   DESIGN §3
float hs_psi(int p, float h, float eta1) {
    return 2.0f * float(p) * hs_safe_asin(h / eta1) - 2.0f * hs_safe_asin(h);
}

// d phi / dh = 2p / (eta' cos gamma_t) - 2 / cos gamma_i
float hs_dphi_dh(int p, float h, float eta1) {
    float cos_gi = max(hs_safe_sqrt(1.0f - h * h), 1e-6f);
    float cos_gt = hs_safe_sqrt(1.0f - hs_sqr(h / eta1));
    return 2.0f * float(p) / (eta1 * cos_gt) - 2.0f / cos_gi;
}

// d^2 phi / dh^2 = 2p sin gamma_t / (eta'^2 cos^3 gamma_t) - 2 sin gamma_i / cos^3 gamma_i
float hs_d2phi_dh2(int p, float h, float eta1) {
    float cos_gi = max(hs_safe_sqrt(1.0f - h * h), 1e-6f);
    float sin_gt = h / eta1;
    float cos_gt = hs_safe_sqrt(1.0f - sin_gt * sin_gt);
    return 2.0f * float(p) * sin_gt / (eta1 * eta1 * cos_gt * cos_gt * cos_gt)
         - 2.0f * h / (cos_gi * cos_gi * cos_gi);
}

// Optical depth 2 sigma_a / cos theta_t of a pass through the fibre's centre (h = 0).
vec3 hs_absorption_path(vec3 sigma_a, float eta, float sin_td) {
    return sigma_a * (2.0f / hs_safe_sqrt(1.0f - hs_sqr(sin_td / eta)));
}

// One pass through the fibre: the chord 2 cos gamma_t / cos theta_t, sigma_a per unit radius   DESIGN §3
vec3 hs_absorption(vec3 sigma_a, float eta, float sin_td, float h, float eta1) {
    return exp(-hs_absorption_path(sigma_a, eta, sin_td) * hs_safe_sqrt(1.0f - hs_sqr(h / eta1)));
}

// Attenuation A(p, h) = (1 - F)^2 F_inner^{p-1} T^p, A(0, h) = F   DESIGN §3
vec3 hs_attenuation(int p, float h, float eta1, float eta2, vec3 t1) {
    float f_in = hs_fresnel(eta1, eta2, h);
    if (p == 0) return vec3(f_in);
    float a = hs_sqr(1.0f - f_in);
    if (p == 1) return a * t1;
    return a * hs_fresnel(1.0f / eta1, 1.0f / eta2, h / eta1) * t1 * t1;
}

// Root of psi_p(h) = target on an interval where psi_p is monotone and brackets the target:
// Newton steps, falling back to bisection whenever a step leaves the bracket.
float hs_solve_monotone(int p, float eta1, float target, float a, float b) {
    float fa = hs_psi(p, a, eta1) - target;
    float fb = hs_psi(p, b, eta1) - target;
    float lo = fa <= 0.0f ? a : b;
    float hi = fa <= 0.0f ? b : a;
    float h = abs(fb - fa) > 0.0f ? a - fa * (b - a) / (fb - fa) : 0.5f * (a + b);
    for (int it = 0; it < 30; ++it) {
        float fh = hs_psi(p, h, eta1) - target;
        if (fh == 0.0f) break;
        if (fh < 0.0f) lo = h; else hi = h;
        float d = hs_dphi_dh(p, h, eta1);
        float next = d != 0.0f ? h - fh / d : 0.5f * (lo + hi);
        if (!(next > min(lo, hi) && next < max(lo, hi))) next = 0.5f * (lo + hi);
        if (abs(next - h) < 1e-7f) { h = next; break; }
        h = next;
    }
    return h;
}

// Contribution A / |2 dphi/dh| of one root   Marschner 2003 eq. 8
vec3 hs_root_contribution(int p, float h, float eta1, float eta2, vec3 sigma_a, float eta, float sin_td) {
    vec3 t1 = hs_absorption(sigma_a, eta, sin_td, h, eta1);
    float slope = max(abs(2.0f * hs_dphi_dh(p, h, eta1)), 1e-4f);
    return hs_attenuation(p, h, eta1, eta2, t1) / slope;
}

// Adds the root of psi_p = target in [a, b] if psi_p is monotone there and brackets it.
vec3 hs_interval_roots(int p, float target, float a, float b, float eta1, float eta2, vec3 sigma_a,
                       float eta, float sin_td) {
    float pa = hs_psi(p, a, eta1);
    float pb = hs_psi(p, b, eta1);
    if (target < min(pa, pb) || target > max(pa, pb) || a >= b) return vec3(0.0f);
    float h = hs_solve_monotone(p, eta1, target, a, b);
    return hs_root_contribution(p, h, eta1, eta2, sigma_a, eta, sin_td);
}

// The caustic h_c = sqrt((4 - eta'^2)/3) where d phi(2, h)/dh = 0; 0 when eta' >= 2.
float hs_caustic_h(float eta1) { return eta1 < 2.0f ? sqrt((4.0f - eta1 * eta1) / 3.0f) : 0.0f; }

// N_p(phi), summed over every root h of phi(p, h) = phi (one for R and TT, up to three for TRT)   DESIGN §3
vec3 hs_azimuthal_exact(int p, float phi, float eta1, float eta2, vec3 sigma_a, float eta, float sin_td) {
    if (p == 0) {
        float gamma_i = -0.5f * hs_wrap(phi);
        return vec3(hs_fresnel(eta1, eta2, sin(gamma_i)) * max(cos(gamma_i), 0.0f) * 0.25f);
    }
    float target = hs_wrap(phi - float(p) * HS_PI);
    if (p == 1) return hs_interval_roots(1, target, -1.0f, 1.0f, eta1, eta2, sigma_a, eta, sin_td);
    if (eta1 >= 2.0f) return hs_interval_roots(2, target, -1.0f, 1.0f, eta1, eta2, sigma_a, eta, sin_td);
    float hc = hs_caustic_h(eta1);
    return hs_interval_roots(2, target, -1.0f, -hc, eta1, eta2, sigma_a, eta, sin_td)
         + hs_interval_roots(2, target, -hc, hc, eta1, eta2, sigma_a, eta, sin_td)
         + hs_interval_roots(2, target, hc, 1.0f, eta1, eta2, sigma_a, eta, sin_td);
}

// N_TRT(0), the same sum as hs_azimuthal_exact(2, 0, ...) with one root solve instead of three:
// psi_2 is odd in h and A(2, h) / |dphi/dh| even, so the roots of psi_2 = 0 are h = 0 and, when
// eta' < 2, a pair +-h_o of equal contributions (h_o in (h_c, 1)).
vec3 hs_azimuthal_trt_forward(float eta1, float eta2, vec3 sigma_a, float eta, float sin_td) {
    vec3 n = hs_root_contribution(2, 0.0f, eta1, eta2, sigma_a, eta, sin_td);
    if (eta1 >= 2.0f) return n;
    return n + 2.0f * hs_interval_roots(2, 0.0f, hs_caustic_h(eta1), 1.0f, eta1, eta2, sigma_a, eta, sin_td);
}

// Where the glint rule puts the TRT caustic: h_c, its strength t, its width in h, its azimuth phi_c.
struct HsCaustic {
    float h;
    float t;
    float dh;
    float phi;
    float curvature; // |d^2 phi / dh^2| at h_c (eta' < 2)
};

// Marschner's caustic rule   DESIGN §3
HsCaustic hs_caustic(float eta1, HsFiber f) {
    HsCaustic c;
    if (eta1 < 2.0f) {
        c.h = hs_caustic_h(eta1);
        c.t = 1.0f;
        c.curvature = max(abs(hs_d2phi_dh2(2, c.h, eta1)), 1e-6f);
        c.dh = min(f.delta_h_M, 2.0f * sqrt(2.0f * f.w_c / c.curvature));
    } else {
        c.h = 0.0f;
        c.curvature = 0.0f;
        c.t = 1.0f - smoothstep(2.0f, 2.0f + f.delta_eta, eta1);
        c.dh = f.delta_h_M;
    }
    c.phi = hs_wrap(hs_psi(2, c.h, eta1));
    return c;
}

// A(2, h_c): the attenuation at the caustic, which the glint carries.
vec3 hs_caustic_attenuation(HsCaustic c, float eta1, float eta2, float eta, float sin_td, HsFiber f) {
    return hs_attenuation(2, c.h, eta1, eta2, hs_absorption(f.sigma_a, eta, sin_td, c.h, eta1));
}

// eta*(phi_h) of an elliptical fibre of eccentricity a, given cos 2 phi_h   DESIGN §3 (TRT only)
float hs_eta_star(float eta, float a, float cos_2phi_h) {
    float e1 = 2.0f * (eta - 1.0f) * a * a - eta + 2.0f;
    float e2 = 2.0f * (eta - 1.0f) / (a * a) - eta + 2.0f;
    return 0.5f * ((e1 + e2) + cos_2phi_h * (e1 - e2));
}

// N_TRT with the caustic removed and the glint added, for index eta (eta* with eccentricity)   DESIGN §3
vec3 hs_azimuthal_trt(float phi, float eta, float sin_td, HsFiber f) {
    float eta1 = hs_bravais_eta1(eta, sin_td);
    float eta2 = hs_bravais_eta2(eta, sin_td);
    vec3 n = hs_azimuthal_exact(2, phi, eta1, eta2, f.sigma_a, eta, sin_td);
    HsCaustic c = hs_caustic(eta1, f);
    float y_minus = 0.5f * hs_sqr(hs_wrap(phi - c.phi) / f.w_c);
    float y_plus = 0.5f * hs_sqr(hs_wrap(phi + c.phi) / f.w_c);
    float g_minus = exp(-y_minus);
    float g_plus = exp(-y_plus);
    vec3 a_c = hs_caustic_attenuation(c, eta1, eta2, eta, sin_td, f);
    // 1 - t g = (1 - t) + t (1 - e^{-y}), without cancellation next to the caustic
    float keep = ((1.0f - c.t) + c.t * hs_one_minus_exp(y_minus)) * ((1.0f - c.t) + c.t * hs_one_minus_exp(y_plus));
    return n * keep
         + c.t * f.k_G * a_c * c.dh * (g_minus + g_plus) / (HS_SQRT_TWO_PI * f.w_c);
}

// S(wi, wo) per lobe, including 1/cos^2 theta_d; the fibre's major axis is phi = 0   DESIGN §3
HsLobes hs_marschner(vec3 wi, vec3 wo, HsFiber f) {
    float theta_i = hs_theta(wi);
    float theta_o = hs_theta(wo);
    float phi_i = hs_phi(wi);
    float phi_o = hs_phi(wo);
    float theta_h = 0.5f * (theta_i + theta_o);
    float sin_td = sin(0.5f * (theta_o - theta_i));
    float inv_cos2 = 1.0f / hs_sqr(hs_cos_td(sin_td));
    float phi = phi_o - phi_i;
    float eta1 = hs_bravais_eta1(f.eta, sin_td);
    float eta2 = hs_bravais_eta2(f.eta, sin_td);

    HsLobes s;
    s.R = hs_longitudinal(theta_h, hs_lobe_alpha(f, 0), hs_lobe_beta(f, 0)) * inv_cos2
        * hs_azimuthal_exact(0, phi, eta1, eta2, f.sigma_a, f.eta, sin_td);
    s.TT = hs_longitudinal(theta_h, hs_lobe_alpha(f, 1), hs_lobe_beta(f, 1)) * inv_cos2
         * hs_azimuthal_exact(1, phi, eta1, eta2, f.sigma_a, f.eta, sin_td);
    float eta_star = hs_eta_star(f.eta, f.eccentricity, cos(phi_i + phi_o));
    s.TRT = hs_longitudinal(theta_h, hs_lobe_alpha(f, 2), hs_lobe_beta(f, 2)) * inv_cos2
          * hs_azimuthal_trt(phi, eta_star, sin_td, f);
    return s;
}

#endif
