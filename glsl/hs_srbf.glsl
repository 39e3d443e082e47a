// Xu's Gaussian SRBF G(w; xi, lambda) = exp(2 (w.xi - 1) / lambda^2): evaluation, products, integrals.
#ifndef HS_SRBF_GLSL
#define HS_SRBF_GLSL
#include "hs_common.glsl"

// G(w; xi, lambda), the leading sign as corrected in DESIGN §4.4 (seed §3)
float hs_srbf(vec3 w, vec3 xi, float lambda) { return exp(hs_gc_kappa(lambda) * (dot(w, xi) - 1.0f)); }

// (1 - e^{-2r}) / r, finite at r = 0.
float hs_one_minus_exp2_over(float r) { return r > 1e-4f ? (1.0f - exp(-2.0f * r)) / r : 2.0f - 2.0f * r; }

// Integral over the sphere of G: pi lambda^2 (1 - e^{-4/lambda^2})
float hs_srbf_integral(float lambda) { return HS_TWO_PI * hs_one_minus_exp2_over(hs_gc_kappa(lambda)); }

// G(w; xi1, l1) G(w; xi2, l2) = amplitude G(w; xi, lambda): r = k1 xi1 + k2 xi2, k = 2/l^2.
struct HsSrbfProduct {
    float amplitude;
    vec3 xi;
    float lambda;
    float kappa; // |r| = 2 / lambda^2
};

HsSrbfProduct hs_srbf_product(vec3 xi1, float l1, vec3 xi2, float l2) {
    float k1 = hs_gc_kappa(l1);
    float k2 = hs_gc_kappa(l2);
    vec3 r = k1 * xi1 + k2 * xi2;
    float rn = length(r);
    HsSrbfProduct p;
    // exp(|r| - k1 - k2), written without cancellation: |r| - k1 - k2 = -k1 k2 |xi1 - xi2|^2 / (|r| + k1 + k2)
    vec3 d = xi1 - xi2;
    p.amplitude = exp(-k1 * k2 * dot(d, d) / (rn + k1 + k2));
    p.xi = rn > 0.0f ? r / rn : xi1;
    p.lambda = rn > 0.0f ? sqrt(2.0f / rn) : 1e6f;
    p.kappa = rn;
    return p;
}

// Integral over the sphere of G1 G2 = 4 pi e^{-(k1 + k2)} sinh|r| / |r|   seed §1, corrected in DESIGN §4.3
float hs_srbf_convolution(vec3 xi1, float l1, vec3 xi2, float l2) {
    HsSrbfProduct p = hs_srbf_product(xi1, l1, xi2, l2);
    return p.amplitude * HS_TWO_PI * hs_one_minus_exp2_over(p.kappa);
}

// ---- the head's diffuse shading: an SRBF light against the clamped cosine

// Gauss-Legendre on [-1, 1], 8 nodes: the i-th positive node (i = 0 .. 3) and its weight.
vec2 hs_gauss_legendre8(int i) {
    if (i == 0) return vec2(0.1834346424956498f, 0.3626837833783620f);
    if (i == 1) return vec2(0.5255324099163290f, 0.3137066458778873f);
    if (i == 2) return vec2(0.7966664774136267f, 0.2223810344533745f);
    return vec2(0.9602898564975363f, 0.1012285362903763f);
}

// The mean over phi of max(0, a + b cos phi), b >= 0: (a phi0 + sqrt(b^2 - a^2)) / pi, cos phi0 = -a / b
// (phi0 through atan, as Mesa's acos is a short polynomial: see hs_safe_asin).
float hs_ring_clamped_mean(float a, float b) {
    if (a >= b) return max(a, 0.0f);
    if (a <= -b) return 0.0f;
    float r = hs_safe_sqrt(b * b - a * a);
    return (a * atan(r, -a) + r) / HS_PI;
}

// Integral over [a, b] of e^{k (t - 1)} t dt = [e^{k (t - 1)} (t / k - 1 / k^2)], written so that the
// 1 / k^2 terms cancel without a difference of two large numbers.
float hs_exp_t_integral(float k, float a, float b) {
    float ea = exp(k * (a - 1.0f)), eb = exp(k * (b - 1.0f));
    return (b * eb - a * ea) / k - eb * hs_one_minus_exp(k * (b - a)) / (k * k);
}

// E(mu, lambda) = integral over the sphere of G(w; xi, lambda) max(0, n.w) dw, mu = n.xi: the irradiance a
// surface of normal n receives from a unit SRBF light (Lambertian shading is albedo / pi E). Over the rings of
// directions at t = w.xi, G is constant and the clamped cosine's mean over a ring is closed form
// (hs_ring_clamped_mean of a = t mu, b = sqrt(1 - t^2) sqrt(1 - mu^2)); for |t| > s = sqrt(1 - mu^2) a ring
// lies wholly above or below the horizon and the mean is max(0, t mu), integrated exactly
// (hs_exp_t_integral); the rings that cross the horizon, |t| <= s, take 8 Gauss-Legendre nodes in
// u = e^{k (t - 1)} (e^{k (t - 1)} dt = du / k), which follows the light's falloff. Relative to the light's
// integral the error is below 1e-3 for lambda in [0.03, 8] (tests/unit/test_head.cpp).
float hs_srbf_cosine(float mu, float lambda) {
    float k = hs_gc_kappa(lambda);
    float m = clamp(mu, -1.0f, 1.0f);
    float s = hs_safe_sqrt(1.0f - m * m);
    float whole = m >= 0.0f ? m * hs_exp_t_integral(k, s, 1.0f) : m * hs_exp_t_integral(k, -1.0f, -s);
    float u0 = exp(-k * (1.0f + s)), u1 = exp(k * (s - 1.0f));
    float band = 0.0f;
    if (u1 > 1e-30f) {
        float half_width = 0.5f * (u1 - u0), middle = 0.5f * (u1 + u0);
        for (int i = 0; i < 8; ++i) {
            vec2 node = hs_gauss_legendre8(i >> 1);
            float u = middle + ((i & 1) == 1 ? node.x : -node.x) * half_width;
            float t = clamp(1.0f + log(u) / k, -1.0f, 1.0f);
            band += node.y * hs_ring_clamped_mean(t * m, hs_safe_sqrt(1.0f - t * t) * s);
        }
        band *= half_width / k;
    }
    return HS_TWO_PI * (whole + band);
}

#endif
