// Xu's light-independent fits of TT and TRT (seed §3.3, §3.4), direct and from their per-edit tables over
// |theta_d|, sigma_a (one channel) and the mean of cos 2 phi_h (eta* of eccentric fibres).
#ifndef HS_XU_FITS_GLSL
#define HS_XU_FITS_GLSL
#include "hs_marschner.glsl"
#include "hs_circular.glsl"
#include "hs_tables.glsl"

// Taylor coefficients of exp(-s cos gamma_t) = exp(-s sqrt(1 - h^2/eta'^2)) in h: a0 + a2 h^2 + a4 h^4   seed §3.3
void hs_absorption_taylor(vec3 s, float eta1, HS_OUT(vec3) a0, HS_OUT(vec3) a2, HS_OUT(vec3) a4) {
    a0 = exp(-s);
    a2 = a0 * s / (2.0f * eta1 * eta1);
    a4 = a0 * (s * s + s) / (8.0f * hs_sqr(eta1 * eta1));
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

// TT's fit N_TT ~ amplitude g^c(phi; pi, width^-2), per channel   seed §3.3
struct HsTtFit {
    vec3 amplitude;
    vec3 width; // kappa^{-1/2}: interpolates more evenly than kappa
};

// TRT's fit: b1 (g^c(phi; phi*, kappa_w) + g^c(phi; -phi*, kappa_w)) + e2 g^c(phi; 0, width_c^-2) / its
// integral. eta' >= 2 has the single Gaussian in the centre term (b1 = 0). The centre term keeps its
// energy e2 (not its amplitude) so that interpolating across eta' = 2 keeps the lobe's energy.
struct HsTrtFit {
    vec3 b1;
    vec3 e2;
    vec3 width_c;
    float phi_star;
};

// b_TT = N_TT(pi) (the root h = 0) and the energy (1/2) sum_k a_k K^TT_k, fitted per channel   seed §3.3
HsTtFit hs_xu_tt_fit(HsFiber f, float theta_d) {
    float sin_td = sin(theta_d);
    float eta1 = hs_bravais_eta1(f.eta, sin_td);
    float eta2 = hs_bravais_eta2(f.eta, sin_td);
    vec3 peak = hs_root_contribution(1, 0.0f, eta1, eta2, f.sigma_a, f.eta, sin_td);
    vec3 a0, a2, a4;
    hs_absorption_taylor(hs_absorption_path(f.sigma_a, f.eta, sin_td), eta1, a0, a2, a4);
    vec3 k = hs_table_K_TT(hs_k_coord(f.eta, theta_d));
    vec3 energy = 0.5f * (a0 * k[0] + a2 * k[1] + a4 * k[2]);
    HsTtFit t;
    for (int c = 0; c < 3; ++c) {
        float amplitude, kappa;
        hs_gc_fit(peak[c], energy[c], amplitude, kappa);
        t.amplitude[c] = amplitude;
        t.width[c] = inversesqrt(max(kappa, 1e-8f));
    }
    return t;
}

// TRT's centre lobe width for eta' >= 2, where the glints fade (t = 1 - smoothstep(2, 2 + delta_eta, eta')): the
// glints' w_c at eta' = 2, blended into `width_beyond`, the lobe's own width once they are gone (the seed's through
// its peak and energy; the improved variant's tables pass the exact lobe's standard deviation).
float hs_xu_trt_centre_width(HsFiber f, float eta1, float width_beyond) {
    return mix(f.w_c, width_beyond, smoothstep(2.0f, 2.0f + f.delta_eta, eta1));
}

// The TRT fit's shape for a given lobe energy: three circular Gaussians when eta' < 2 (b1 carries what the
// centre term's e2 leaves of the energy), one when eta' >= 2 through N_TRT(0) and the energy, the centre
// width blended across 2 .. 2 + delta_eta keeping its energy, for index eta (eta* with eccentricity)
// seed §3.4, §3.5
HsTrtFit hs_xu_trt_fit_energy(HsFiber f, float eta, float theta_d, vec3 energy) {
    float sin_td = sin(theta_d);
    float eta1 = hs_bravais_eta1(eta, sin_td);
    float eta2 = hs_bravais_eta2(eta, sin_td);
    vec3 n0 = hs_azimuthal_trt_forward(eta1, eta2, f.sigma_a, eta, sin_td);
    HsCaustic caustic = hs_caustic(eta1, f);
    HsTrtFit t;
    float kappa_w = 1.0f / (f.w_c * f.w_c);
    if (eta1 < 2.0f) {
        t.phi_star = max(abs(caustic.phi), 1e-3f);
        float kappa_c = hs_gc_kappa(t.phi_star);
        vec3 b2 = hs_sqr(1.0f - hs_gc(0.0f, t.phi_star, kappa_w)) * n0;
        t.e2 = b2 * hs_gc_integral(kappa_c);
        t.b1 = max((energy - t.e2) / (2.0f * hs_gc_integral(kappa_w)), vec3(0.0f));
        t.width_c = vec3(t.phi_star * 0.70710678f); // kappa_c = 2 / phi*^2
        return t;
    }
    t.phi_star = 1e-3f; // where the eta' < 2 branch's side lobes meet as eta' -> 2
    t.b1 = vec3(0.0f);
    t.e2 = energy;
    for (int c = 0; c < 3; ++c) {
        float amplitude, kappa3;
        hs_gc_fit(n0[c], energy[c], amplitude, kappa3);
        t.width_c[c] = hs_xu_trt_centre_width(f, eta1, inversesqrt(max(kappa3, 1e-8f)));
    }
    return t;
}

// TRT's fit with the seed's energy: (1/2) sum_k c_k K^TRT_k (Taylor coefficients of T^2) and the glint rule's
// asymptotic change   seed §3.4
HsTrtFit hs_xu_trt_fit(HsFiber f, float eta, float theta_d) {
    float sin_td = sin(theta_d);
    float eta1 = hs_bravais_eta1(eta, sin_td);
    float eta2 = hs_bravais_eta2(eta, sin_td);
    vec3 c0, c2, c4;
    hs_absorption_taylor(2.0f * hs_absorption_path(f.sigma_a, eta, sin_td), eta1, c0, c2, c4);
    vec3 k = hs_table_K_TRT(hs_k_coord(eta, theta_d));
    vec3 energy = 0.5f * (c0 * k[0] + c2 * k[1] + c4 * k[2]);
    vec3 n0 = hs_azimuthal_trt_forward(eta1, eta2, f.sigma_a, eta, sin_td);
    HsCaustic caustic = hs_caustic(eta1, f);
    energy = max(energy + hs_glint_energy_change(caustic, eta1, eta2, eta, sin_td, n0, energy, f), vec3(0.0f));
    return hs_xu_trt_fit_energy(f, eta, theta_d, energy);
}

// The light's azimuthal integral of the fits: concentration kappa' and Phi = phi_o - phi_j   seed §3.3, §3.4
vec3 hs_xu_tt_apply(HsTtFit t, float kappa, float phi) {
    vec3 result;
    for (int c = 0; c < 3; ++c)
        result[c] = t.amplitude[c] * hs_gc_product_integral(kappa, 1.0f / (t.width[c] * t.width[c]), phi - HS_PI);
    return result;
}

vec3 hs_xu_trt_apply(HsTrtFit t, float w_c, float kappa, float phi) {
    float kappa_w = 1.0f / (w_c * w_c);
    float sides = hs_gc_product_integral(kappa, kappa_w, phi - t.phi_star) +
                  hs_gc_product_integral(kappa, kappa_w, phi + t.phi_star);
    vec3 result;
    for (int c = 0; c < 3; ++c) {
        float kappa_c = 1.0f / (t.width_c[c] * t.width_c[c]);
        result[c] = t.b1[c] * sides + t.e2[c] / hs_gc_integral(kappa_c) * hs_gc_product_integral(kappa, kappa_c, phi);
    }
    return result;
}

// The per-edit tables (engine/approx/xu_fit_tables.h builds them): node j of |theta_d| at
// HS_K_THETA_MAX j / (HS_FIT_THETA_SIZE - 1); node i of sigma_a on a fixed log grid,
// sigma_i = HS_FIT_SIGMA_OFFSET (e^{i HS_FIT_SIGMA_STEP} - 1), of which a table holds i in
// [sigma_first, sigma_first + sigma_size) covering the scene's sigma_a times the painted scales; node l of
// the mean of cos 2 phi_h at -1 + 2 l / (cos2_size - 1) (cos2_size 1 for circular fibres, whose eta* is eta).
// Sizes chosen by the measured interpolation error (tests/unit/test_xu_fit_tables.cpp, docs/rendering.md).
const int HS_FIT_THETA_SIZE = 64;
const float HS_FIT_SIGMA_OFFSET = 0.01f;
const float HS_FIT_SIGMA_STEP = 0.0625f;
const int HS_FIT_COS2_SIZE = 9;

struct HsFitAxes {
    float sigma_first;
    float sigma_size;
    float cos2_size;
};

float hs_fit_sigma_index(float sigma) { return log(1.0f + max(sigma, 0.0f) / HS_FIT_SIGMA_OFFSET) / HS_FIT_SIGMA_STEP; }
float hs_fit_sigma_at(int i) { return HS_FIT_SIGMA_OFFSET * (exp(float(i) * HS_FIT_SIGMA_STEP) - 1.0f); }
float hs_fit_theta_at(int j) { return HS_K_THETA_MAX * float(j) / float(HS_FIT_THETA_SIZE - 1); }
float hs_fit_cos2_at(int l, int size) { return size > 1 ? -1.0f + 2.0f * float(l) / float(size - 1) : 0.0f; }

// TRT's theta_d axis on a layer of index eta: the fit changes form where eta' reaches 2, at
// sin^2 theta* = (4 - eta^2) / 3, so no cell straddles theta*: nodes 0 .. n1 - 1 over [0, theta*] (the last
// just before it) and n1 .. HS_FIT_THETA_SIZE - 1 over [theta*, HS_K_THETA_MAX] (the first just after).
// split = (theta*, n1), n1 = 0 when eta' stays on one side (one segment). Computed on the CPU, uploaded.
vec2 hs_fit_trt_split(float eta) {
    float s2 = (4.0f - eta * eta) / 3.0f;
    if (s2 <= 0.0f || s2 >= 1.0f) return vec2(0.0f);
    float theta_star = hs_safe_asin(sqrt(s2));
    if (theta_star >= HS_K_THETA_MAX - 0.05f) return vec2(0.0f);
    float n1 = clamp(floor(float(HS_FIT_THETA_SIZE) * theta_star / HS_K_THETA_MAX + 0.5f), 2.0f,
                     float(HS_FIT_THETA_SIZE - 2));
    return vec2(theta_star, n1);
}

float hs_fit_trt_theta_at(int j, vec2 split) {
    if (split.y < 1.0f) return hs_fit_theta_at(j);
    int n1 = int(split.y);
    if (j < n1) return j == n1 - 1 ? split.x - 1e-5f : split.x * float(j) / float(n1 - 1);
    if (j == n1) return split.x + 1e-5f;
    return split.x + (HS_K_THETA_MAX - split.x) * float(j - n1) / float(HS_FIT_THETA_SIZE - 1 - n1);
}

float hs_fit_trt_theta_coord(float abs_theta_d, vec2 split) {
    if (split.y < 1.0f) return hs_node_coord(abs_theta_d / HS_K_THETA_MAX, HS_FIT_THETA_SIZE);
    float x = abs_theta_d < split.x
                  ? (abs_theta_d / split.x) * (split.y - 1.0f)
                  : split.y + min((abs_theta_d - split.x) / (HS_K_THETA_MAX - split.x), 1.0f) *
                                  (float(HS_FIT_THETA_SIZE - 1) - split.y);
    return (0.5f + x) / float(HS_FIT_THETA_SIZE);
}

// Texture coordinate of sigma_a (y) on a table with texel-centred nodes; TT's of |theta_d| and sigma_a.
float hs_fit_sigma_coord(HsFitAxes ax, float sigma) {
    float i = clamp(hs_fit_sigma_index(sigma) - ax.sigma_first, 0.0f, ax.sigma_size - 1.0f);
    return (0.5f + i) / ax.sigma_size;
}

vec2 hs_fit_coord(HsFitAxes ax, float abs_theta_d, float sigma) {
    return vec2(hs_node_coord(abs_theta_d / HS_K_THETA_MAX, HS_FIT_THETA_SIZE), hs_fit_sigma_coord(ax, sigma));
}

// The host samples the tables with linear filtering (GL textures in shaders, glsl_mirror.h's nodes in C++):
// TT (amplitude, width), TRT (b1, e2, width_c, phi*) of one channel, TRT on one cos 2 phi_h layer.
HsFitAxes hs_xu_fit_axes(HsFiber f);
vec2 hs_xu_fit_split(HsFiber f, int layer); // hs_fit_trt_split of the layer's eta*
vec2 hs_table_xu_TT(HsFiber f, vec2 uv);
vec4 hs_table_xu_TRT(HsFiber f, vec2 uv, int layer);
vec4 hs_table_xu_TRT_improved(HsFiber f, vec2 uv, int layer); // the improved variant's nodes (exact energy)

HsTtFit hs_xu_tt_tabulated(HsFiber f, float theta_d) {
    HsFitAxes ax = hs_xu_fit_axes(f);
    float abs_td = abs(theta_d);
    HsTtFit t;
    for (int c = 0; c < 3; ++c) {
        vec2 v = hs_table_xu_TT(f, hs_fit_coord(ax, abs_td, f.sigma_a[c]));
        t.amplitude[c] = v.x;
        t.width[c] = v.y;
    }
    return t;
}

// improved: the improved variant's table (hs_table_xu_TRT_improved: the same fit through the exact energy)
vec4 hs_xu_trt_layer(HsFiber f, float abs_td, float v, int layer, bool improved) {
    vec2 uv = vec2(hs_fit_trt_theta_coord(abs_td, hs_xu_fit_split(f, layer)), v);
    return improved ? hs_table_xu_TRT_improved(f, uv, layer) : hs_table_xu_TRT(f, uv, layer);
}

vec4 hs_xu_trt_node_lerp(HsFiber f, HsFitAxes ax, float abs_td, float v, float mean_cos2, bool improved) {
    if (ax.cos2_size < 1.5f) return hs_xu_trt_layer(f, abs_td, v, 0, improved);
    float x = clamp(0.5f * (mean_cos2 + 1.0f), 0.0f, 1.0f) * (ax.cos2_size - 1.0f);
    float l0 = min(floor(x), ax.cos2_size - 2.0f);
    return mix(hs_xu_trt_layer(f, abs_td, v, int(l0), improved), hs_xu_trt_layer(f, abs_td, v, int(l0) + 1, improved),
               x - l0);
}

HsTrtFit hs_xu_trt_tabulated(HsFiber f, float theta_d, float mean_cos2, bool improved) {
    HsFitAxes ax = hs_xu_fit_axes(f);
    float abs_td = abs(theta_d);
    HsTrtFit t;
    for (int c = 0; c < 3; ++c) {
        vec4 v = hs_xu_trt_node_lerp(f, ax, abs_td, hs_fit_sigma_coord(ax, f.sigma_a[c]), mean_cos2, improved);
        t.b1[c] = v.x;
        t.e2[c] = v.y;
        t.width_c[c] = v.z;
        if (c == 0) t.phi_star = v.w; // the same in every channel: it does not depend on sigma_a
    }
    return t;
}

#endif
