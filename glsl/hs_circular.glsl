// Circular Gaussians g^c(x; mu, kappa) = exp(kappa (cos(x - mu) - 1)): exact integrals, products, fits.
#ifndef HS_CIRCULAR_GLSL
#define HS_CIRCULAR_GLSL
#include "hs_special.glsl"

// Code works in the concentration kappa = hs_gc_kappa(lambda) so that a flat lobe (kappa = 0) needs
// no infinite width.
float hs_gc(float x, float mu, float kappa) { return exp(kappa * (cos(x - mu) - 1.0f)); }

// Exact integral over one period: 2 pi e^{-kappa} I0(kappa)   DESIGN §4.7
float hs_gc_integral(float kappa) { return HS_TWO_PI * hs_bessel_i0e(kappa); }

// The narrow-lobe form sqrt(pi) lambda that Xu uses (seed §3.3); wrong for wide lobes.
float hs_gc_integral_narrow(float lambda) { return HS_SQRT_PI * lambda; }

// Integral over one period of g^c(x; mu1, k1) g^c(x; mu2, k2), exact: the product of two circular
// Gaussians is a circular Gaussian of concentration |k1 e^{i mu1} + k2 e^{i mu2}|. d_mu = mu1 - mu2.
float hs_gc_product_integral(float k1, float k2, float d_mu) {
    float s = sin(0.5f * d_mu);
    float r = hs_safe_sqrt(hs_sqr(k1 + k2) - 4.0f * k1 * k2 * s * s);
    float denom = r + k1 + k2;
    float log_scale = denom > 0.0f ? -4.0f * k1 * k2 * s * s / denom : 0.0f;
    return HS_TWO_PI * exp(log_scale) * hs_bessel_i0e(r);
}

// The concentration whose unit-peak circular Gaussian has the given integral: solves
// 2 pi e^{-k} I0(k) = area; 0 (flat) when area >= 2 pi.
float hs_gc_kappa_for_area(float area) {
    float q = area / HS_TWO_PI;
    if (q >= 1.0f) return 0.0f;
    if (q < 0.3f) {
        // narrow: e^{-k} I0(k) = s/sqrt(2 pi) (1 + s^2/8 + 9 s^4/128 + ...), s = k^{-1/2}, by fixed point,
        // which is the answer below q = 0.05 and a close start for Newton in s above it
        float s = HS_SQRT_TWO_PI * q;
        for (int it = 0; it < 4; ++it) s = HS_SQRT_TWO_PI * q / (1.0f + s * s * (0.125f + 0.0703125f * s * s));
        if (q < 0.05f) return 1.0f / (s * s);
        for (int it = 0; it < 3; ++it) {
            float k = 1.0f / (s * s);
            float i0e = hs_bessel_i0e(k);
            s -= (i0e - q) / ((hs_bessel_i1e(k) - i0e) * (-2.0f * k / s));
        }
        return 1.0f / (s * s);
    }
    // wide: e^{-k} I0(k) is convex and decreasing in k, so Newton climbs to the root without
    // overshooting from any start below it; 1 - q is one (the tangent at 0 lies under the curve)
    float k = 1.0f - q;
    for (int it = 0; it < 12; ++it) {
        float i0e = hs_bessel_i0e(k);
        float step = (i0e - q) / (i0e - hs_bessel_i1e(k));
        k += step;
        if (step <= 1e-6f * k) break;
    }
    return k;
}

// A circular Gaussian through a peak value with a given energy: the width from the energy, then the
// amplitude re-derived from the exact integral so that the energy is kept exactly   seed §3.3
void hs_gc_fit(float peak, float energy, HS_OUT(float) amplitude, HS_OUT(float) kappa) {
    if (peak <= 0.0f || energy <= 0.0f) {
        amplitude = 0.0f;
        kappa = 1.0f;
        return;
    }
    kappa = hs_gc_kappa_for_area(energy / peak);
    amplitude = energy / hs_gc_integral(kappa);
}

#endif
