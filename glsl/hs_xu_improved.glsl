// xu's improved variant (issue 14 §2): R from least-squares C_k, TT with compact support, and a
// Laplace-centred Gauss-Hermite longitudinal quadrature over the exact light profile (seed §3, corrected).
#ifndef HS_XU_IMPROVED_GLSL
#define HS_XU_IMPROVED_GLSL
#include "hs_xu.glsl"

// The host samples these tables with linear filtering (GL textures in shaders, approx/xu_tables.cpp in C++):
// R's least-squares coefficients c_0 .. c_5 of F(x) ~ sum_j c_j x^j, x = cos(phi/2), on the K tables' (eta,
// theta_d) grid (group 0: c_0 .. c_3, group 1: c_4, c_5); and the von Mises partial mass
// V(kappa, x) = int_0^x e^{kappa (cos t - 1)} dt / (2 pi e^{-kappa} I0(kappa)) for x in [0, pi] on the C_k grid.
#ifndef __cplusplus
vec4 hs_table_R_fit(int group, vec2 uv);
float hs_table_vm_partial(vec2 uv);
#endif
// TT's pedestal fit (amplitude a', width s) of hs_xu_tt_improved_node at (|theta_d|, sigma_a): the same
// layout as hs_table_xu_TT, its improved nodes.
vec2 hs_table_xu_TT_improved(HsFiber f, vec2 uv);

// Inner integral of R with C_k(theta_d, eta) = c_{k-1} / 4 fitted by least squares to the exact N_R = x F(x) / 4
// (Schlick's coefficients of seed §3.1 are 6-36% low; scripts/stability_analysis.md §4)
vec3 hs_xu_azimuthal_R_improved(HsFiber f, HsAzimuthalSample a) {
    vec2 k_uv = hs_k_coord(f.eta, a.theta_d);
    vec4 c_a = hs_table_R_fit(0, k_uv);
    vec4 c_b = hs_table_R_fit(1, k_uv);
    vec2 uv = hs_ck_coord(a.kappa, a.phi);
    vec4 light_a = hs_table_C4(0, uv); // means of x^1 .. x^4 under the light
    vec4 light_b = hs_table_C4(1, uv); // x^5, x^6
    // the quintic can dip a little below zero where F is near zero and steep (extreme eta and theta_d)
    float sum = max(dot(c_a, light_a) + c_b.x * light_b.x + c_b.y * light_b.y, 0.0f);
    return vec3(0.25f * sum * hs_gc_integral(a.kappa));
}

// V(kappa, x) extended to x in [-2 pi, 2 pi]: odd, and V(x) = 1 - V(2 pi - x) past pi.
float hs_vm_partial(float kappa, float x) {
    float ax = min(abs(x), HS_TWO_PI);
    float folded = ax <= HS_PI ? ax : HS_TWO_PI - ax;
    float v = hs_table_vm_partial(hs_ck_coord(kappa, folded)); // the C_k grid's (kappa, |x|) coordinates
    v = ax <= HS_PI ? v : 1.0f - v;
    return x < 0.0f ? -v : v;
}

// Fraction of e^{kappa (cos(psi - mu) - 1)}'s mass over one period that lies in [-H, H] (mu in [-pi, pi]).
float hs_vm_interval(float kappa, float mu, float half_width) {
    return clamp(hs_vm_partial(kappa, half_width - mu) - hs_vm_partial(kappa, -half_width - mu), 0.0f, 1.0f);
}

// TT's azimuthal range about phi = pi: |phi - pi| <= H = pi - 2 asin(1/eta'); the exact N_TT is zero beyond.
float hs_tt_half_range(float eta1) { return HS_PI - 2.0f * hs_safe_asin(min(1.0f, 1.0f / eta1)); }
// The improved TT lobe's support, |psi| < HS_TT_SUPPORT H: the exact N_TT falls to zero much faster than
// linearly at the range's edge (its h -> +-1 rays enter at grazing incidence, where the Fresnel transmission
// and the spread dh/dphi both vanish): at eta 1.55, theta_d 0 it is 0.006 / 0.0015 / 0.0002 of its peak at
// 0.9 / 0.94 / 0.97 H (hairshade eval's S), a lobe that meets zero at H itself about 0.02 / 0.011 / 0.005, and
// narrow lights there saw 3-8x the exact TT (most of the improved variant's worst TT samples lay at 0.84-0.98 H).
// Ending the lobe short of H, refitted to the same peak and energy (hs_xu_tt_improved_node), measured over
// scripts/xu_accuracy_report.py's 1,500 samples: total p95 11.6% at 1, 9.7% at 0.95, 8.5% at 0.93, 9.4% at 0.9
// (TT's own p95 4.8% -> 2.9% at 0.93); chosen by that measurement.
const float HS_TT_SUPPORT = 0.93f;
float hs_tt_lobe_half_range(float eta1) { return HS_TT_SUPPORT * hs_tt_half_range(eta1); }

// Inner integral of TT with a lobe of compact support: N_TT ~ a' (g^c(psi; 0, s^-2) - g^c(H'; 0, s^-2)) for
// |psi| = |phi - pi| < H', 0 beyond (a Gaussian less its value at the support's edge, so that it meets zero
// there, just inside the exact lobe's range: H' = HS_TT_SUPPORT H), a' and s fitted to the exact peak and
// energy (hs_xu_tt_improved_node).
// Against the light's circular Gaussian L: a' (int_{-H'}^{H'} L g - g(H') int_{-H'}^{H'} L), each the full
// period's closed form (hs_gc_product_integral, hs_gc_integral) times the fraction within [-H', H'].
vec3 hs_xu_azimuthal_TT_improved(HsFiber f, HsAzimuthalSample a) {
    float sin_td = sin(a.theta_d);
    float half_width = hs_tt_lobe_half_range(hs_bravais_eta1(f.eta, sin_td));
    float psi = hs_wrap(a.phi - HS_PI);
    float light_in = hs_gc_integral(a.kappa) * hs_vm_interval(a.kappa, psi, half_width);
    HsFitAxes ax = hs_xu_fit_axes(f);
    float abs_td = abs(a.theta_d);
    vec3 result;
    for (int c = 0; c < 3; ++c) {
        vec2 v = hs_table_xu_TT_improved(f, hs_fit_coord(ax, abs_td, f.sigma_a[c]));
        float k_lobe = 1.0f / max(v.y * v.y, 1e-8f);
        // the product L g is a circular Gaussian of concentration |kappa e^{i psi} + k_lobe| about mu
        vec2 z = vec2(a.kappa * cos(psi) + k_lobe, a.kappa * sin(psi));
        float r = length(z);
        float mu = atan(z.y, z.x);
        float inside = hs_gc_product_integral(a.kappa, k_lobe, psi) * hs_vm_interval(r, mu, half_width);
        float edge = exp(k_lobe * (cos(half_width) - 1.0f));
        result[c] = v.x * max(inside - edge * light_in, 0.0f);
    }
    return result;
}

// The concentration at which a circular Gaussian of concentration k meets the linear Gaussian e^{-k d^2 / 2} at
// distance d from its centre, blended towards k for lights wider than the lobe: the glint rule's lobes are linear
// Gaussians, whose tails fall off faster than e^{k (cos d - 1)} (3.5x lower at 70 degrees for w_c 15 degrees).
float hs_linear_tail_kappa(float k, float kappa_light, float d) {
    float s = sin(0.5f * d);
    float ratio = abs(d) > 1e-3f ? hs_sqr(0.5f * d / s) : 1.0f; // (d^2 / 2) / (1 - cos d)
    float narrow = kappa_light / (kappa_light + k);
    return k * (1.0f + narrow * (ratio - 1.0f));
}

// hs_xu_trt_apply with every lobe given linear-Gaussian tails (hs_linear_tail_kappa), as the glint rule's are
vec3 hs_xu_trt_apply_improved(HsTrtFit t, float w_c, float kappa, float phi) {
    float kappa_w = 1.0f / (w_c * w_c);
    float d_minus = hs_wrap(phi - t.phi_star), d_plus = hs_wrap(phi + t.phi_star);
    float sides = hs_gc_product_integral(kappa, hs_linear_tail_kappa(kappa_w, kappa, d_minus), d_minus) +
                  hs_gc_product_integral(kappa, hs_linear_tail_kappa(kappa_w, kappa, d_plus), d_plus);
    float d = hs_wrap(phi);
    vec3 result;
    for (int c = 0; c < 3; ++c) {
        float kappa_c = 1.0f / (t.width_c[c] * t.width_c[c]);
        float centre = hs_gc_product_integral(kappa, hs_linear_tail_kappa(kappa_c, kappa, d), d);
        result[c] = t.b1[c] * sides + t.e2[c] / hs_gc_integral(kappa_c) * centre;
    }
    return result;
}

// Inner integral of TRT: the seed's three-Gaussian fit through the lobe's exact energy, with the glint rule's
// (hs_xu_trt_improved_node; the seed's energy is an asymptotic estimate, +8% / -3% / -18% at eta' 1.55 / 1.75 /
// 2.15)
vec3 hs_xu_azimuthal_TRT_improved(HsFiber f, HsAzimuthalSample a) {
    return hs_xu_trt_apply_improved(hs_xu_trt_tabulated(f, a.theta_d, hs_xu_trt_mean_cos2(f, a), true), f.w_c, a.kappa,
                                    a.phi);
}

vec3 hs_xu_azimuthal_improved(int p, HsFiber f, HsAzimuthalSample a) {
    if (p == 0) return hs_xu_azimuthal_R_improved(f, a);
    if (p == 1) return hs_xu_azimuthal_TT_improved(f, a);
    return hs_xu_azimuthal_TRT_improved(f, a);
}

// Gauss-Hermite nodes and weights for the weight e^{-x^2}, three points.
const float HS_GH3_X = 1.2247448714f;
const float HS_XU_LAYER_EPS = 0.1f; // rad, about 5.7 deg
const float HS_GH3_W_SIDE = 0.2954089752f;
const float HS_GH3_W_CENTRE = 1.1816359006f;

// The longitudinal exponent of lobe p: log of g^c(theta_i; theta_j, kappa) M_p cos^2 theta_i / cos^2 theta_d up to a
// constant, theta_d = (theta_o - theta_i) / 2, and its first two derivatives in theta_i (x, y, z).
vec3 hs_xu_exponent(float theta_i, float theta_j, float theta_o, float kappa, float mu_m, float var_m) {
    float c = max(cos(theta_i), 1e-6f);
    float t = sin(theta_i) / c;
    float half_d = 0.5f * (theta_o - theta_i);
    float cd = max(cos(half_d), 1e-3f); // hs_cos_td's clamp
    float td = sin(half_d) / cd;
    return vec3(kappa * (cos(theta_i - theta_j) - 1.0f) - 0.5f * hs_sqr(theta_i - mu_m) / var_m + 2.0f * log(c) -
                    2.0f * log(cd),
                -kappa * sin(theta_i - theta_j) - (theta_i - mu_m) / var_m - 2.0f * t - td,
                -kappa * cos(theta_i - theta_j) - 1.0f / var_m - 2.0f / (c * c) + 0.5f / (cd * cd));
}

// M_p(xi_j, lambda_j) with the longitudinal integral of g^c(theta_i; theta_j, kappa_j) M_p(theta_h) cos^2 theta_i /
// cos^2 theta_d N_p over theta_i in [-pi/2, pi/2] (seed §3) by a three-point Gauss-Hermite rule about the
// maximum of the exponent of g^c M_p cos^2 theta_i / cos^2 theta_d (Laplace): the light's exact profile instead
// of seed §3.2's Gaussian, whose thin tails lose far-off lights; cos^2 theta_i in the exponent keeps the rule
// inside the poles when a lobe or the light lies beyond one, 1/cos^2 theta_d moves it towards grazing theta_d;
// no erf.
vec3 hs_xu_lobe_improved(int p, HsFiber f, HsXuGeometry geo) {
    float mu_m = 2.0f * hs_lobe_alpha(f, p) - geo.theta_o; // M_p in theta_i: mean mu_m, variance (2 beta)^2
    float var_m = hs_sqr(2.0f * hs_lobe_beta(f, p));
    float kappa = geo.kappa_j;
    float var_l = 1.0f / max(kappa, 1e-6f);
    const float edge = HS_HALF_PI - 1e-3f;
    // start at the Gaussian product's centre, at least its width inside the poles: Newton from next to a pole
    // crawls (the exponent's log cos theta_i is a barrier there)
    float inner = max(HS_HALF_PI - sqrt(var_l * var_m / (var_l + var_m)), 0.0f);
    float t = clamp((geo.theta_j * var_m + mu_m * var_l) / (var_l + var_m), -inner, inner);
    for (int it = 0; it < 4; ++it) { // Newton on the exponent, which is concave within the poles
        vec3 e = hs_xu_exponent(t, geo.theta_j, geo.theta_o, kappa, mu_m, var_m);
        t = clamp(t - e.y / min(e.z, -1e-6f), -edge, edge);
    }
    vec3 e0 = hs_xu_exponent(t, geo.theta_j, geo.theta_o, kappa, mu_m, var_m);
    float sigma = inversesqrt(max(-e0.z, 1e-6f));
    // The far pole's layer: with the viewer within HS_XU_LAYER_EPS of the fibre axis, cos^2 theta_i / cos^2 theta_d
    // drops from about 4 to 0 within 90 deg - |theta_o| of the far pole; when the rule's far node lies beyond that
    // pole, the product is one-sided there, and a three-point Gauss-Laguerre rule in the distance u from the pole,
    // about e^{-u / h} with h from the smooth part's slope and curvature at the pole, replaces Gauss-Hermite.
    float far_pole = geo.theta_o >= 0.0f ? -HS_HALF_PI : HS_HALF_PI;
    float into = -sign(far_pole); // from the far pole into the domain
    float eps = HS_HALF_PI - abs(geo.theta_o);
    bool layer = eps < HS_XU_LAYER_EPS && (t - into * 1.7320508f * sigma - far_pole) * into < 0.0f;
    float slope = -into * (-kappa * sin(far_pole - geo.theta_j) - (far_pole - mu_m) / var_m); // -dE_s/du at u = 0
    float curvature = kappa * cos(far_pole - geo.theta_j) + 1.0f / var_m;                   // -d2E_s/du2
    float h = 1.0f / (max(slope, 0.0f) + 2.0f * sqrt(max(curvature, 1e-6f))); // within 4% for e^{-s u - c u^2 / 2}, s >= -1.5 sqrt(c)
    HsAzimuthalSample a;
    a.phi = geo.phi;
    a.phi_sum = geo.phi_sum;
    vec3 sum = vec3(0.0f);
    for (int k = 0; k < 3; ++k) {
        float x = float(k - 1) * HS_GH3_X;
        float xl = k == 0 ? 0.4157746f : (k == 1 ? 2.2942804f : 6.2899451f);
        float wl = k == 0 ? 0.7110930f : (k == 1 ? 0.2785177f : 0.0103893f);
        float theta_i = layer ? far_pole + into * xl * h : t + 1.4142136f * sigma * x;
        float inside = abs(theta_i) < HS_HALF_PI ? 1.0f : 0.0f;
        theta_i = clamp(theta_i, -edge, edge);
        float cos_i = cos(theta_i);
        // the exact integrand over the rule's weight (e^{-x^2}, or e^{-x} by the pole), relative to the peak
        float log_w = hs_xu_exponent(theta_i, geo.theta_j, geo.theta_o, kappa, mu_m, var_m).x - e0.x;
        float weight = layer ? wl * exp(min(log_w + xl, 80.0f))
                             : inside * (k == 1 ? HS_GH3_W_CENTRE : HS_GH3_W_SIDE) * exp(min(log_w + x * x, 80.0f));
        a.kappa = geo.kappa_j * cos_i * geo.cos_j;
        a.theta_d = 0.5f * (geo.theta_o - theta_i);
        sum += hs_xu_azimuthal_improved(p, f, a) * weight;
    }
    // M_p's normalisation 1 / (sqrt(2 pi) beta) in theta_h is 2 / (sqrt(2 pi) 2 beta) in theta_i
    float width = layer ? h : 1.4142136f * sigma;
    float scale = exp(e0.x) * width * 2.0f / (HS_SQRT_TWO_PI * 2.0f * hs_lobe_beta(f, p));
    return scale * sum;
}

// All three lobes by the improved variant.
HsLobes hs_xu_convolve_improved(HsFiber f, vec3 wo, vec3 xi, float lambda_j) {
    HsXuGeometry geo = hs_xu_geometry(wo, xi, lambda_j);
    HsLobes l;
    l.R = hs_xu_lobe_improved(0, f, geo);
    l.TT = hs_xu_lobe_improved(1, f, geo);
    l.TRT = hs_xu_lobe_improved(2, f, geo);
    return l;
}

#endif
