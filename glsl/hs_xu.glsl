// Xu et al. 2011's approximate convolution of each Marschner lobe with one Gaussian SRBF light (seed §3).
#ifndef HS_XU_GLSL
#define HS_XU_GLSL
#include "hs_marschner.glsl"
#include "hs_gaussian.glsl"
#include "hs_circular.glsl"
#include "hs_tables.glsl"

// The light's azimuthal integral of each lobe at one longitudinal sample (seed §3): its concentration
// kappa' = 2 cos theta_i cos theta_j / lambda_j^2, Phi = phi_o - phi_j and Phi' = phi_o + phi_j.
struct HsAzimuthalSample {
    float kappa;
    float phi;
    float phi_sum;
    float theta_d;
};

// Schlick coefficients C_k(theta_d, eta) of N_R = sum_k C_k |cos(phi/2)|^k, k = 0..6   seed §3.1
float hs_schlick_coefficient(int k, float eta, float cos_td) {
    if (k == 0) return 0.0f;
    if (k == 1) return 0.25f;
    float f0 = hs_sqr((1.0f - eta) / (1.0f + eta));
    int n = k - 1;
    float binom = (n == 1 || n == 4) ? 5.0f : ((n == 2 || n == 3) ? 10.0f : 1.0f);
    float power = 1.0f;
    for (int i = 0; i < n; ++i) power *= -cos_td;
    return 0.25f * (1.0f - f0) * binom * power;
}

// Inner integral of R: sum_k C_k(theta_d, eta) C_k(lambda', Phi)   seed §3.1
vec3 hs_xu_azimuthal_R(HsFiber f, HsAzimuthalSample a) {
    // C_k(lambda', Phi) = table mean x the light's integral (the table stores means)
    float cos_td = cos(a.theta_d);
    vec2 uv = hs_ck_coord(a.kappa, a.phi);
    float sum = 0.0f;
    for (int k = 1; k < HS_CK_ORDERS; ++k) sum += hs_schlick_coefficient(k, f.eta, cos_td) * hs_table_C(k, uv);
    return vec3(sum * hs_gc_integral(a.kappa));
}

// Taylor coefficients of exp(-s cos gamma_t) = exp(-s sqrt(1 - h^2/eta'^2)) in h: a0 + a2 h^2 + a4 h^4   seed §3.3
void hs_absorption_taylor(vec3 s, float eta1, HS_OUT(vec3) a0, HS_OUT(vec3) a2, HS_OUT(vec3) a4) {
    a0 = exp(-s);
    a2 = a0 * s / (2.0f * eta1 * eta1);
    a4 = a0 * (s * s + s) / (8.0f * hs_sqr(eta1 * eta1));
}

// Inner integral of TT: N_TT ~ b g^c(phi; pi, kappa_TT) times the light's circular Gaussian   seed §3.3
vec3 hs_xu_azimuthal_TT(HsFiber f, HsAzimuthalSample a) {
    float sin_td = sin(a.theta_d);
    float eta1 = hs_bravais_eta1(f.eta, sin_td);
    float eta2 = hs_bravais_eta2(f.eta, sin_td);
    // b_TT = N_TT(pi), the single root h = 0
    vec3 peak = hs_root_contribution(1, 0.0f, eta1, eta2, f.sigma_a, f.eta, sin_td);
    // energy: (1/2) sum_k a_k K^TT_k with the Taylor coefficients of T
    vec3 a0, a2, a4;
    hs_absorption_taylor(hs_absorption_path(f.sigma_a, f.eta, sin_td), eta1, a0, a2, a4);
    vec3 k = hs_table_K_TT(hs_k_coord(f.eta, a.theta_d));
    vec3 energy = 0.5f * (a0 * k[0] + a2 * k[1] + a4 * k[2]);
    vec3 result = vec3(0.0f);
    for (int c = 0; c < 3; ++c) {
        float amplitude, kappa;
        hs_gc_fit(peak[c], energy[c], amplitude, kappa);
        result[c] = amplitude * hs_gc_product_integral(a.kappa, kappa, a.phi - HS_PI);
    }
    return result;
}

// Energy that Marschner's glint rule adds to N_TRT: the glint k_G A(2, h_c) dh on each side, less the
// caustic neighbourhood it removes (asymptotic in the caustic's curvature). hairshade's extension of
// Xu's TRT fit, which has no k_G; its error is measured in scripts/reports/.
vec3 hs_glint_energy_change(HsCaustic c, float eta1, float eta2, float eta, float sin_td, vec3 n0, vec3 energy,
                            HsFiber f) {
    vec3 a_c = hs_caustic_attenuation(c, eta1, eta2, eta, sin_td, f);
    vec3 removed;
    if (eta1 < 2.0f) {
        // 2 sides x A_c Gamma(5/4) 8^{1/4} sqrt(w_c / |phi''(h_c)|)
        removed = a_c * (2.0f * 1.5243713f * sqrt(f.w_c / c.curvature));
    } else {
        // N ~ E g(phi; 0, sigma_3) (the single-Gaussian fit) times 1 - (1 - t g_w)^2, integrated:
        // E [2t (1 + sigma^2/w^2)^{-1/2} - t^2 (1 + 2 sigma^2/w^2)^{-1/2}]
        for (int ch = 0; ch < 3; ++ch) {
            float amplitude, kappa3;
            hs_gc_fit(n0[ch], energy[ch], amplitude, kappa3);
            float r = 1.0f / (max(kappa3, 1e-8f) * f.w_c * f.w_c); // sigma_3^2 / w_c^2
            removed[ch] = energy[ch] * (2.0f * c.t * inversesqrt(1.0f + r) - c.t * c.t * inversesqrt(1.0f + 2.0f * r));
        }
    }
    return 2.0f * c.t * f.k_G * a_c * c.dh - min(removed, energy);
}

// Inner integral of TRT: three circular Gaussians when eta' < 2, one when eta' >= 2, the centre width
// blended across 2 .. 2 + delta_eta keeping its energy   seed §3.4, eccentricity through C_2 (§3.5)
vec3 hs_xu_azimuthal_TRT(HsFiber f, HsAzimuthalSample a) {
    float sin_td = sin(a.theta_d);
    // mean of cos 2 phi_h over the light: 2 C_2 / C_0 - 1 at Phi' = phi_o + phi_j   DESIGN §4.6
    float mean_cos2 = 2.0f * hs_table_C(2, hs_ck_coord(a.kappa, a.phi_sum)) - 1.0f;
    float eta = hs_eta_star(f.eta, f.eccentricity, mean_cos2);
    float eta1 = hs_bravais_eta1(eta, sin_td);
    float eta2 = hs_bravais_eta2(eta, sin_td);
    // energy (1/2) sum_k c_k K^TRT_k with the Taylor coefficients of T^2
    vec3 c0, c2, c4;
    hs_absorption_taylor(2.0f * hs_absorption_path(f.sigma_a, eta, sin_td), eta1, c0, c2, c4);
    vec3 k = hs_table_K_TRT(hs_k_coord(eta, a.theta_d));
    vec3 energy = 0.5f * (c0 * k[0] + c2 * k[1] + c4 * k[2]);
    vec3 n0 = hs_azimuthal_trt_forward(eta1, eta2, f.sigma_a, eta, sin_td);
    HsCaustic caustic = hs_caustic(eta1, f);
    energy = max(energy + hs_glint_energy_change(caustic, eta1, eta2, eta, sin_td, n0, energy, f), vec3(0.0f));

    float kappa_w = 1.0f / (f.w_c * f.w_c);
    if (eta1 < 2.0f) {
        float phi_star = max(abs(caustic.phi), 1e-3f);
        float kappa_c = hs_gc_kappa(phi_star);
        vec3 b2 = hs_sqr(1.0f - hs_gc(0.0f, phi_star, kappa_w)) * n0;
        vec3 b1 = max((energy - b2 * hs_gc_integral(kappa_c)) / (2.0f * hs_gc_integral(kappa_w)), vec3(0.0f));
        return b1 * (hs_gc_product_integral(a.kappa, kappa_w, a.phi - phi_star) +
                     hs_gc_product_integral(a.kappa, kappa_w, a.phi + phi_star))
             + b2 * hs_gc_product_integral(a.kappa, kappa_c, a.phi);
    }
    float blend = smoothstep(2.0f, 2.0f + f.delta_eta, eta1);
    vec3 result = vec3(0.0f);
    for (int c = 0; c < 3; ++c) {
        float amplitude, kappa3;
        hs_gc_fit(n0[c], energy[c], amplitude, kappa3);
        float sigma = mix(f.w_c, inversesqrt(max(kappa3, 1e-8f)), blend);
        float kappa = 1.0f / (sigma * sigma);
        result[c] = energy[c] / hs_gc_integral(kappa) * hs_gc_product_integral(a.kappa, kappa, a.phi);
    }
    return result;
}

vec3 hs_xu_azimuthal(int p, HsFiber f, HsAzimuthalSample a) {
    if (p == 0) return hs_xu_azimuthal_R(f, a);
    if (p == 1) return hs_xu_azimuthal_TT(f, a);
    return hs_xu_azimuthal_TRT(f, a);
}

// One light and one viewer as every lobe's quadrature sees them (seed §3): the angles, the light's
// concentration, and the width l of the light's longitudinal Gaussian
//   g_j(theta_i) = g^c(theta_i; theta_j, lambda_j) ~ exp(-(theta_i - theta_j)^2 / l^2).
// seed §3 takes l = lambda_j. Here l keeps the light's longitudinal energy, sqrt(pi) l being the exact
// integral of g^c (DESIGN §4.7), so that wide lights are not dimmed by the Gaussian's thinner tails;
// past lambda ~ 2.6 that width would fall below lambda_j (the exact integral saturates at 2 pi), so
// lambda_j is kept there.
struct HsXuGeometry {
    float theta_o;
    float theta_j;
    float cos_j;
    float kappa_j;
    float width;
    float phi;     // phi_o - phi_j, wrapped
    float phi_sum; // phi_o + phi_j, wrapped
};

HsXuGeometry hs_xu_geometry(vec3 wo, vec3 xi, float lambda_j) {
    HsXuGeometry g;
    g.theta_o = hs_theta(wo);
    g.theta_j = hs_theta(xi);
    g.cos_j = max(cos(g.theta_j), 0.0f); // float asin(1) > pi/2
    g.kappa_j = hs_gc_kappa(lambda_j);
    g.width = max(lambda_j, hs_gc_integral(g.kappa_j) / HS_SQRT_PI);
    g.phi = hs_wrap(hs_phi(wo) - hs_phi(xi));
    g.phi_sum = hs_wrap(hs_phi(wo) + hs_phi(xi));
    return g;
}

// M_p(xi_j, lambda_j): lobe p of the convolution of S with the light, with an m-interval quadrature in
// theta_i of g_j(theta_i) M_p(theta_h) cos^2 theta_i / cos^2 theta_d N_p   seed §3, §3.2
vec3 hs_xu_lobe(int p, HsFiber f, HsXuGeometry geo, int m) {
    // g_j(theta_i) = sqrt(pi) l g^u(theta_i; theta_j, l); M_p(theta_h) = 2 g^u(theta_i; 2 alpha_p - theta_o, 2 sqrt(2) beta_p)
    float alpha = hs_lobe_alpha(f, p);
    float beta = hs_lobe_beta(f, p);
    HsGauss1D g = hs_gu_product(geo.theta_j, geo.width, 2.0f * alpha - geo.theta_o, 2.8284271f * beta);
    float scale = HS_SQRT_PI * geo.width * 2.0f * g.scale;
    HsQuadrature q = hs_quadrature_points(g.mu, g.lambda, m);
    HsAzimuthalSample a;
    a.phi = geo.phi;
    a.phi_sum = geo.phi_sum;
    for (int s = 0; s <= q.m; ++s) {
        float cos_i = cos(q.x[s]);
        if (cos_i <= 1e-6f) continue;
        a.kappa = geo.kappa_j * cos_i * geo.cos_j;
        a.theta_d = 0.5f * (geo.theta_o - q.x[s]);
        float cos_td = hs_cos_td(sin(a.theta_d));
        q.f[s] = hs_xu_azimuthal(p, f, a) * (cos_i * cos_i / (cos_td * cos_td));
    }
    // the linear pieces' erf differences can round a vanishing lobe a hair below zero
    return max(scale * hs_piecewise_linear_gauss(q, g.mu, g.lambda), vec3(0.0f));
}

// All three lobes of the approximate convolution term I(w_o; xi_j, lambda_j)   seed §3
HsLobes hs_xu_convolve(HsFiber f, vec3 wo, vec3 xi, float lambda_j, int m) {
    HsXuGeometry geo = hs_xu_geometry(wo, xi, lambda_j);
    HsLobes l;
    l.R = hs_xu_lobe(0, f, geo, m);
    l.TT = hs_xu_lobe(1, f, geo, m);
    l.TRT = hs_xu_lobe(2, f, geo, m);
    return l;
}

#endif
