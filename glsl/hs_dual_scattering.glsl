// Zinke et al. 2008's dual scattering approximation of multiple scattering, per Gaussian SRBF light (as Ren
// et al. 2010 do): the averaged attenuations, shifts and spreads of the exact model, per-edit tables of them
// over |theta_d| and sigma_a, the global (forward) and local (backward) terms, and their light integral.
#ifndef HS_DUAL_SCATTERING_GLSL
#define HS_DUAL_SCATTERING_GLSL
#include "hs_shading.glsl"

// Zinke 2008 §4.2, §5: the density factors of forward (global) and backward (local) scattering, his 0.7.
// Measured against the path tracer (docs/rendering.md, multiple scattering): with the effective transmittance
// the mean of exp over a wide light's lobe (engine/hair/transmittance.h) 0.7 puts blond xu + dual nearer the
// truth than 1 on every map (64 lights, 8x8 blocks: 0.094, 0.122, 0.128 against 0.102, 0.174, 0.258); with
// one cone a light, 1 had measured better (e8f3c59), the term then too weak where the shadows were too dark.
const float HS_DS_D_F = 0.7f;
const float HS_DS_D_B = 0.7f;
// Fibres crossed towards a light per fibre that the density volume counts, n = HS_DS_CROSSED tau: the default
// extinction (engine/hair/transmittance.h, calibrated against the path tracer's ray-traced shadows), so that at
// it the direct fraction T = e^{-n} is the Poisson chance of crossing none, as T_f's mean assumes.
const float HS_DS_CROSSED = 0.9f;
// The tables' |theta_d| axis: HS_DS_THETA_SIZE nodes over [0, HS_K_THETA_MAX] (89 degrees); sigma_a on the
// fit tables' fixed log grid (hs_xu_fits.glsl), the same nodes as those tables hold (u_xu_fit_axes).
const int HS_DS_THETA_SIZE = 32;
// Offsets h of the numerical azimuthal integration (midpoints over [-1, 1]) of a table node.
const int HS_DS_H_SAMPLES = 128;
// a_f is kept below 1 in the geometric series of A_b (no absorption, grazing angles).
const float HS_DS_MAX_AF = 0.98f;

// Zinke's averages of one parameter set at one theta_d, per channel: the attenuations a_f, a_b (the
// fraction of the light a fibre scatters into the forward |phi| > pi/2 and backward |phi| < pi/2 half
// circles of azimuths), and the lobe shifts and widths averaged with the lobes' energies in each half as
// weights, in units of alpha_R and beta_R (alpha_p = c_p alpha_R, beta_p = b_p beta_R: a painted beta_R
// scales them without a new table): alpha_f = alpha_R x shift_f, beta_f = beta_R x width_f (RMS).
struct HsDualNode {
    vec3 a_f;
    vec3 a_b;
    vec3 shift_f;
    vec3 shift_b;
    vec3 width_f;
    vec3 width_b;
};

float hs_ds_shift_coefficient(int p) { return p == 0 ? 1.0f : (p == 1 ? -0.5f : -1.5f); }
float hs_ds_width_coefficient(int p) { return p == 0 ? 1.0f : (p == 1 ? 0.5f : 2.0f); }

// The node from the exact model (glsl/hs_marschner.glsl): the energy of N_p on each half circle, by the
// change of variables int N_p dphi = (1/2) int A(p, h) dh (every root counted, tests/unit/test_marschner.cpp),
// h at HS_DS_H_SAMPLES midpoints, each sample on the half its phi(p, h) falls in; TRT's glint rule adds its
// energy change (hs_glint_energy_change) to the half of its caustic. Circular fibres (eta, not eta*).
HsDualNode hs_ds_node(HsFiber f, float theta_d) {
    float sin_td = sin(theta_d);
    float eta1 = hs_bravais_eta1(f.eta, sin_td);
    float eta2 = hs_bravais_eta2(f.eta, sin_td);
    vec3 forward[3];
    vec3 backward[3];
    float dh = 2.0f / float(HS_DS_H_SAMPLES);
    for (int p = 0; p < 3; ++p) {
        forward[p] = vec3(0.0f);
        backward[p] = vec3(0.0f);
        for (int k = 0; k < HS_DS_H_SAMPLES; ++k) {
            float h = -1.0f + (float(k) + 0.5f) * dh;
            vec3 t1 = hs_absorption(f.sigma_a, f.eta, sin_td, h, eta1);
            vec3 e = 0.5f * dh * hs_attenuation(p, h, eta1, eta2, t1);
            float phi = hs_wrap(hs_psi(p, h, eta1) + float(p) * HS_PI);
            if (abs(phi) > HS_HALF_PI) forward[p] += e;
            else backward[p] += e;
        }
    }
    HsCaustic c = hs_caustic(eta1, f);
    vec3 n0 = hs_azimuthal_trt_forward(eta1, eta2, f.sigma_a, f.eta, sin_td);
    vec3 glint = hs_glint_energy_change(c, eta1, eta2, f.eta, sin_td, n0, forward[2] + backward[2], f);
    if (abs(c.phi) > HS_HALF_PI) forward[2] = max(forward[2] + glint, vec3(0.0f));
    else backward[2] = max(backward[2] + glint, vec3(0.0f));

    HsDualNode n;
    n.a_f = forward[0] + forward[1] + forward[2];
    n.a_b = backward[0] + backward[1] + backward[2];
    vec3 sf = vec3(0.0f), sb = vec3(0.0f), wf = vec3(0.0f), wb = vec3(0.0f);
    for (int p = 0; p < 3; ++p) {
        sf += hs_ds_shift_coefficient(p) * forward[p];
        sb += hs_ds_shift_coefficient(p) * backward[p];
        wf += hs_sqr(hs_ds_width_coefficient(p)) * forward[p];
        wb += hs_sqr(hs_ds_width_coefficient(p)) * backward[p];
    }
    for (int ch = 0; ch < 3; ++ch) {
        float af = max(n.a_f[ch], 1e-12f), ab = max(n.a_b[ch], 1e-12f);
        n.shift_f[ch] = sf[ch] / af;
        n.shift_b[ch] = sb[ch] / ab;
        n.width_f[ch] = sqrt(wf[ch] / af);
        n.width_b[ch] = sqrt(wb[ch] / ab);
    }
    return n;
}

// The node of the table at |theta_d| node j (HS_DS_THETA_SIZE of them).
float hs_ds_theta_at(int j) { return HS_K_THETA_MAX * float(j) / float(HS_DS_THETA_SIZE - 1); }

// The host samples the table with linear filtering (a GL 2D array texture in shaders, glsl_mirror.h's node
// values in C++): layer 0 (a_f, width_f, a_b, shift_f), layer 1 (shift_b, width_b, 0, 0) of one channel; the
// forward values of the fibres on a light's path are in layer 0 alone.
vec4 hs_table_ds(HsFiber f, vec2 uv, int layer);

// The node values at |theta_d| and each channel's sigma_a, from the table.
HsDualNode hs_ds_tabulated(HsFiber f, float abs_theta_d) {
    HsFitAxes ax = hs_xu_fit_axes(f);
    float u = hs_node_coord(min(abs_theta_d, HS_K_THETA_MAX) / HS_K_THETA_MAX, HS_DS_THETA_SIZE);
    HsDualNode n;
    for (int ch = 0; ch < 3; ++ch) {
        vec2 uv = vec2(u, hs_fit_sigma_coord(ax, f.sigma_a[ch]));
        vec4 a = hs_table_ds(f, uv, 0);
        vec4 b = hs_table_ds(f, uv, 1);
        n.a_f[ch] = a.x;
        n.width_f[ch] = a.y;
        n.a_b[ch] = a.z;
        n.shift_f[ch] = a.w;
        n.shift_b[ch] = b.x;
        n.width_b[ch] = b.y;
    }
    return n;
}

// The forward attenuation a_f (clamped as hs_ds_channel does) and width (in units of beta_R) of the fibres
// on a light's path at |theta_d| (T_f = e^{-n (1 - a_f)}, sigma_f^2 = beta_f^2 n): layer 0 alone, half the fetches of
// hs_ds_tabulated.
struct HsDualPath {
    vec3 a_f;
    vec3 width_f;
};

HsDualPath hs_ds_tabulated_path(HsFiber f, float abs_theta_d) {
    HsFitAxes ax = hs_xu_fit_axes(f);
    float u = hs_node_coord(min(abs_theta_d, HS_K_THETA_MAX) / HS_K_THETA_MAX, HS_DS_THETA_SIZE);
    HsDualPath p;
    for (int ch = 0; ch < 3; ++ch) {
        vec4 a = hs_table_ds(f, vec2(u, hs_fit_sigma_coord(ax, f.sigma_a[ch])), 0);
        p.a_f[ch] = min(max(a.x, 0.0f), HS_DS_MAX_AF);
        p.width_f[ch] = a.y;
    }
    return p;
}

// What one channel of one light needs: Zinke's averages in radians and his back-scattering A_b, Delta_b,
// sigma_b (Zinke 2008 eq. 14-16: A_b = A_1 + A_3, the light back-scattered after 1 and 3 backward
// events between any number of forward ones).
struct HsDualChannel {
    float a_f, a_b;
    float alpha_f, alpha_b, beta_f, beta_b;
    float A_b, delta_b, sigma_b;
};

HsDualChannel hs_ds_channel(HsDualNode n, int ch, HsFiber f) {
    HsDualChannel c;
    c.a_f = min(max(n.a_f[ch], 0.0f), HS_DS_MAX_AF);
    c.a_b = max(n.a_b[ch], 0.0f);
    c.alpha_f = f.alpha_R * n.shift_f[ch];
    c.alpha_b = f.alpha_R * n.shift_b[ch];
    c.beta_f = f.beta_R * n.width_f[ch];
    c.beta_b = f.beta_R * n.width_b[ch];
    float af2 = c.a_f * c.a_f, ab2 = c.a_b * c.a_b, ab3 = ab2 * c.a_b;
    float one = 1.0f - af2;
    c.A_b = c.a_b * af2 / one + ab3 * af2 / (one * one * one); // Zinke eq. 14
    c.delta_b = c.alpha_b * (1.0f - 2.0f * ab2 / (one * one)) +
                c.alpha_f * (2.0f * one * one + 4.0f * af2 * ab2) / (one * one * one); // eq. 15
    float bf2 = c.beta_f * c.beta_f, bb2 = c.beta_b * c.beta_b;
    c.sigma_b = (1.0f + HS_DS_D_B * af2) * (c.a_b * sqrt(2.0f * bf2 + bb2) + ab3 * sqrt(2.0f * bf2 + 3.0f * bb2)) /
                max(c.a_b + ab3 * (2.0f * c.beta_f + 3.0f * c.beta_b), 1e-12f); // eq. 16, as published
    c.sigma_b = max(c.sigma_b, 1e-3f);
    return c;
}

// The forward-scattered transmittance through n fibres, each passing a_f on: the mean of a_f^K over the
// fibres K really crossed, Poisson of mean n (n is the density's expectation over the light's rays, not a
// count), e^{-n (1 - a_f)}; Zinke's a_f^n takes every ray to cross exactly n. It includes the rays that cross
// none (e^{-n}), which the direct fraction already counts.
float hs_ds_forward_transmittance(float a_f, float n) { return exp(-n * (1.0f - a_f)); }

// The fibres crossed towards a light, n = HS_DS_CROSSED tau, from its effective transmittance
// T = exp(-sigma tau) (sigma = shadows.extinction): 0 without self-shadowing or with sigma = 0. The march
// stops at T = 1e-4 (hs_transmittance), which caps n at HS_DS_CROSSED ln(1e4) / sigma (9.2 at the default sigma).
float hs_ds_crossings(float transmittance, float extinction) {
    if (!(extinction > 0.0f)) return 0.0f;
    return HS_DS_CROSSED * -log(clamp(transmittance, 1e-4f, 1.0f)) / extinction;
}

// Unit-area Gaussian of theta_h, mean `shift`, standard deviation `sigma` (Zinke's g).
float hs_ds_gauss(float theta_h, float shift, float sigma) { return hs_longitudinal(theta_h, shift, sigma); }

// The pointwise dual-scattering term at one (wi, wo) (fibre frame), per channel, to be integrated as
// L(wi) F cos theta_i d omega_i, for a light whose direct fraction (effective transmittance) is
// `direct` and `n` fibres away. hairshade's normalisation of S (M_p unit-area in theta_h, N_p carrying
// the lobe's energy over phi, 1/cos^2 theta_d): the forward-scattered light arrives spread over the half
// circle of azimuths about the light's (Zinke's S_f), so a lobe of energy E answers it with
// E w(phi) / pi, w_b = (1 + cos phi)/2 on the backward side, w_f = (1 - cos phi)/2 forward (the box-filtered
// lobe to first order in cos phi; Zinke takes the forward mean for all phi). Zinke 2008 §5 (eq. 18-21):
//   F_direct  = direct (f_s + d_b f_back(sigma_b^2))                       (f_s: the single scattering, not here)
//   F_scatter = (T_f - direct)^+ d_f (f_s^G + d_b f_back(sigma_b^2 + sigma_f^2))
//   T_f = e^{-n (1 - a_f)}, sigma_f^2 = beta_f^2 n   (hs_ds_forward_transmittance, where Zinke's eq. 8 has
//                                          a_f^n; eq. 9; d_f once, in F_scatter; a_f and beta_f of the fibres on
//                                          the way, at |theta_d| = |theta_i|: forward scattering keeps theta)
//   f_s^G = [a_f w_f g(theta_h - alpha_f, beta_f^2 + sigma_f^2) + a_b w_b g(theta_h - alpha_b, beta_b^2 + sigma_f^2)] / (pi cos^2 theta_d)
//   f_back(s^2) = A_b w_b g(theta_h - Delta_b, s^2) / (pi cos^2 theta_d)
// (Zinke's 2 A_b / pi and pi d_b are his normalisation of the same energies.)
vec3 hs_ds_pointwise(HsFiber f, vec3 wi, vec3 wo, float direct, float n) {
    float theta_i = hs_theta(wi), theta_o = hs_theta(wo);
    float theta_h = 0.5f * (theta_i + theta_o);
    float theta_d = 0.5f * (theta_o - theta_i);
    float phi = hs_phi(wo) - hs_phi(wi);
    float w_b = 0.5f * (1.0f + cos(phi)), w_f = 1.0f - w_b;
    float inv = 1.0f / (HS_PI * hs_sqr(cos(theta_d)));
    HsDualNode node = hs_ds_tabulated(f, abs(theta_d));
    HsDualNode path = hs_ds_tabulated(f, abs(theta_i));
    vec3 out_ = vec3(0.0f);
    for (int ch = 0; ch < 3; ++ch) {
        HsDualChannel c = hs_ds_channel(node, ch, f);
        HsDualChannel on_path = hs_ds_channel(path, ch, f);
        float t_f = hs_ds_forward_transmittance(on_path.a_f, n), s2 = on_path.beta_f * on_path.beta_f * n;
        float local = direct * HS_DS_D_B * c.A_b * w_b * hs_ds_gauss(theta_h, c.delta_b, c.sigma_b);
        float global = c.a_f * w_f * hs_ds_gauss(theta_h, c.alpha_f, sqrt(c.beta_f * c.beta_f + s2)) +
                       c.a_b * w_b * hs_ds_gauss(theta_h, c.alpha_b, sqrt(c.beta_b * c.beta_b + s2)) +
                       HS_DS_D_B * c.A_b * w_b * hs_ds_gauss(theta_h, c.delta_b, sqrt(c.sigma_b * c.sigma_b + s2));
        out_[ch] = (local + max(t_f - direct, 0.0f) * HS_DS_D_F * global) * inv;
    }
    return out_;
}

// One Gaussian term against the light: the integral over theta_i in [-pi/2, pi/2] of the light's
// longitudinal Gaussian g_j(theta_i) (xu's, hs_xu_geometry) times g(theta_h - shift, sigma^2), in closed form
// (their product is one Gaussian, its mass over the interval an erf difference), times the slowly varying
// rest at the product's centre theta_i = mu (hs_ds_light_rest). Returns (the product's scale times its mass,
// its centre mu).
vec2 hs_ds_light_mass(HsXuGeometry geo, float shift, float sigma) {
    // g(theta_h) = 2 g^u(theta_i; 2 shift - theta_o, 2 sqrt(2) sigma); g_j = sqrt(pi) l g^u(theta_i; theta_j, l)
    HsGauss1D g = hs_gu_product(geo.theta_j, geo.width, 2.0f * shift - geo.theta_o, 2.8284271f * sigma);
    float mass = 0.5f * hs_erf_difference((-HS_HALF_PI - g.mu) / g.lambda, (HS_HALF_PI - g.mu) / g.lambda);
    return vec2(g.scale * mass, g.mu);
}

// The slowly varying rest of a term at theta_i = mu: cos^2 theta_i / cos^2 theta_d and the light's azimuthal
// integral of w_b and of w_f, exactly: int g^c(phi; phi_j, kappa') (1 +- cos(phi_o - phi)) / 2 dphi
// = 2 pi e^-kappa' I_0(kappa') (1 +- (I_1 / I_0)(kappa') cos(phi_o - phi_j)) / 2, kappa' = kappa_j cos mu cos theta_j,
// with g_j's and g's constant factors. Returns (backward-weighted, forward-weighted).
vec2 hs_ds_light_rest(HsXuGeometry geo, float mu) {
    float theta_i = clamp(mu, -HS_HALF_PI, HS_HALF_PI);
    float cos_i = cos(theta_i);
    float cos_td = cos(0.5f * (geo.theta_o - theta_i));
    float kappa = geo.kappa_j * max(cos_i, 0.0f) * geo.cos_j;
    float i0e = hs_bessel_i0e(kappa);
    float mean_cos = i0e > 0.0f ? hs_bessel_i1e(kappa) / i0e * cos(geo.phi) : 0.0f;
    float value = HS_SQRT_PI * geo.width * 2.0f * cos_i * cos_i / (cos_td * cos_td) * HS_TWO_PI * i0e;
    return value * vec2(0.5f * (1.0f + mean_cos), 0.5f * (1.0f - mean_cos));
}

// The dual-scattering radiance from one Gaussian SRBF light of amplitude L: the integral of
// L G(wi; xi, lambda) F cos theta_i over the sphere, F = hs_ds_pointwise. Approximations (measured against
// numerical integration of hs_ds_pointwise in tests/unit/test_dual_scattering.cpp): the table's values at
// the light's centre, theta_d = (theta_o - theta_j) / 2 for this fibre and |theta_j| for T_f, sigma_f; xu's
// factorisation of the light into a longitudinal Gaussian and a circular one in phi; each of the four
// Gaussian terms by its mass (hs_ds_light_mass, per channel) times its rest (hs_ds_light_rest) at the
// channels' mean centre: the rest varies slowly, and one evaluation a term instead of one a channel saves
// two thirds of its Bessel functions.
vec3 hs_shade_srbf_dual(HsFiber f, HsFrame fr, vec3 wo_world, vec3 xi_world, float lambda, vec3 L, float direct,
                        float n) {
    HsXuGeometry geo = hs_xu_geometry(hs_to_fiber(fr, wo_world), hs_to_fiber(fr, xi_world), lambda);
    HsDualNode node = hs_ds_tabulated(f, abs(0.5f * (geo.theta_o - geo.theta_j)));
    HsDualPath path = hs_ds_tabulated_path(f, abs(geo.theta_j));
    // per channel: the terms' masses (local; global forward, backward, back-scattered) and their weights
    vec2 local[3], forward[3], backward[3], back[3];
    vec4 weights[3];
    vec4 mu = vec4(0.0f);
    for (int ch = 0; ch < 3; ++ch) {
        HsDualChannel c = hs_ds_channel(node, ch, f);
        float path_beta_f = f.beta_R * path.width_f[ch];
        float t_f = hs_ds_forward_transmittance(path.a_f[ch], n), s2 = path_beta_f * path_beta_f * n;
        float scatter = max(t_f - direct, 0.0f) * HS_DS_D_F;
        local[ch] = hs_ds_light_mass(geo, c.delta_b, c.sigma_b);
        forward[ch] = hs_ds_light_mass(geo, c.alpha_f, sqrt(c.beta_f * c.beta_f + s2));
        backward[ch] = hs_ds_light_mass(geo, c.alpha_b, sqrt(c.beta_b * c.beta_b + s2));
        back[ch] = hs_ds_light_mass(geo, c.delta_b, sqrt(c.sigma_b * c.sigma_b + s2));
        weights[ch] = L[ch] / HS_PI * vec4(direct * HS_DS_D_B * c.A_b, scatter * c.a_f, scatter * c.a_b,
                                           scatter * HS_DS_D_B * c.A_b);
        mu += vec4(local[ch].y, forward[ch].y, backward[ch].y, back[ch].y) / 3.0f;
    }
    float rest_local = hs_ds_light_rest(geo, mu.x).x;
    float rest_forward = hs_ds_light_rest(geo, mu.y).y;
    float rest_backward = hs_ds_light_rest(geo, mu.z).x;
    float rest_back = hs_ds_light_rest(geo, mu.w).x;
    vec3 out_ = vec3(0.0f);
    for (int ch = 0; ch < 3; ++ch)
        out_[ch] = dot(weights[ch], vec4(local[ch].x * rest_local, forward[ch].x * rest_forward,
                                         backward[ch].x * rest_backward, back[ch].x * rest_back));
    return out_;
}

#endif
