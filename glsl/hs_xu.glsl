// Xu et al. 2011's approximate convolution of each Marschner lobe with one Gaussian SRBF light (seed §3).
#ifndef HS_XU_GLSL
#define HS_XU_GLSL
#include "hs_marschner.glsl"
#include "hs_gaussian.glsl"
#include "hs_circular.glsl"
#include "hs_tables.glsl"
#include "hs_xu_fits.glsl"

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
// (C_1 .. C_6 of the light in two RGBA fetches: hs_table_C4; k = 0 has a zero coefficient)
vec3 hs_xu_azimuthal_R(HsFiber f, HsAzimuthalSample a) {
    // C_k(lambda', Phi) = table mean x the light's integral (the table stores means)
    float cos_td = cos(a.theta_d);
    vec2 uv = hs_ck_coord(a.kappa, a.phi);
    vec4 light_a = hs_table_C4(0, uv); // k = 1 .. 4
    vec4 light_b = hs_table_C4(1, uv); // k = 5, 6
    float sum = hs_schlick_coefficient(1, f.eta, cos_td) * light_a.x + hs_schlick_coefficient(2, f.eta, cos_td) * light_a.y +
                hs_schlick_coefficient(3, f.eta, cos_td) * light_a.z + hs_schlick_coefficient(4, f.eta, cos_td) * light_a.w +
                hs_schlick_coefficient(5, f.eta, cos_td) * light_b.x + hs_schlick_coefficient(6, f.eta, cos_td) * light_b.y;
    return vec3(sum * hs_gc_integral(a.kappa));
}

// Inner integral of TT: N_TT ~ b g^c(phi; pi, kappa_TT) times the light's circular Gaussian   seed §3.3
// (the fit evaluated directly; hs_xu_azimuthal takes it from the per-edit table)
vec3 hs_xu_azimuthal_TT(HsFiber f, HsAzimuthalSample a) {
    return hs_xu_tt_apply(hs_xu_tt_fit(f, a.theta_d), a.kappa, a.phi);
}

// mean of cos 2 phi_h over the light: 2 C_2 / C_0 - 1 at Phi' = phi_o + phi_j   DESIGN §4.6
float hs_xu_mean_cos2(HsAzimuthalSample a) { return 2.0f * hs_table_C(2, hs_ck_coord(a.kappa, a.phi_sum)) - 1.0f; }

// Inner integral of TRT: three circular Gaussians when eta' < 2, one when eta' >= 2, the centre width
// blended across 2 .. 2 + delta_eta keeping its energy   seed §3.4, eccentricity through C_2 (§3.5)
// (the fit evaluated directly; hs_xu_azimuthal takes it from the per-edit table)
vec3 hs_xu_azimuthal_TRT(HsFiber f, HsAzimuthalSample a) {
    float eta = hs_eta_star(f.eta, f.eccentricity, hs_xu_mean_cos2(a));
    return hs_xu_trt_apply(hs_xu_trt_fit(f, eta, a.theta_d), f.w_c, a.kappa, a.phi);
}

// The same lobes with the fits interpolated in their per-edit tables (what the renderer and its mirror use).
vec3 hs_xu_azimuthal_TT_tabulated(HsFiber f, HsAzimuthalSample a) {
    return hs_xu_tt_apply(hs_xu_tt_tabulated(f, a.theta_d), a.kappa, a.phi);
}

// The mean of cos 2 phi_h the TRT tables' layers are looked up at; circular fibres: eta* = eta whatever cos 2 phi_h,
// and the table has one layer
float hs_xu_trt_mean_cos2(HsFiber f, HsAzimuthalSample a) {
    return f.eccentricity != 1.0f ? hs_xu_mean_cos2(a) : 0.0f;
}

vec3 hs_xu_azimuthal_TRT_tabulated(HsFiber f, HsAzimuthalSample a) {
    return hs_xu_trt_apply(hs_xu_trt_tabulated(f, a.theta_d, hs_xu_trt_mean_cos2(f, a), false), f.w_c, a.kappa, a.phi);
}

// TT and TRT from the per-edit fit tables (clamped at |theta_d| = HS_K_THETA_MAX, 89 degrees, as the K
// tables are). A direct fit for the samples beyond 89 degrees, though never taken, made the unrolled
// shader 2.1x slower on llvmpipe (measured), so there is none.
vec3 hs_xu_azimuthal(int p, HsFiber f, HsAzimuthalSample a) {
    if (p == 0) return hs_xu_azimuthal_R(f, a);
    if (p == 1) return hs_xu_azimuthal_TT_tabulated(f, a);
    return hs_xu_azimuthal_TRT_tabulated(f, a);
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
