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

#endif
