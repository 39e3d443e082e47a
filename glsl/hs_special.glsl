// Special functions the shaders need and GLSL lacks: erf and exponentially scaled Bessel I0, I1.
#ifndef HS_SPECIAL_GLSL
#define HS_SPECIAL_GLSL
#include "hs_common.glsl"

// Complementary error function for x >= 0, Abramowitz & Stegun 7.1.26 (|error| <= 1.5e-7 absolute);
// it keeps its relative precision in the tail, where 1 - erf(x) would cancel.
float hs_erfc_positive(float x) {
    float t = 1.0f / (1.0f + 0.3275911f * x);
    float poly = t * (0.254829592f + t * (-0.284496736f + t * (1.421413741f +
                 t * (-1.453152027f + t * 1.061405429f))));
    return poly * exp(-x * x);
}

// Error function, from the same approximation.
float hs_erf(float x) {
    float y = 1.0f - hs_erfc_positive(abs(x));
    return x < 0.0f ? -y : y;
}

// erf(b) - erf(a) for a <= b, without cancellation when both lie in the same tail. Two erfc evaluations
// and selects, the same arithmetic as erfc(a) - erfc(b), erfc(-b) - erfc(-a) or erf(b) - erf(a) by case:
// llvmpipe runs every side of a divergent branch, so three branches of two evaluations each cost six.
float hs_erf_difference(float a, float b) {
    float ea = hs_erfc_positive(abs(a));
    float eb = hs_erfc_positive(abs(b));
    float straddling = (1.0f - eb) - (-(1.0f - ea));
    return a >= 0.0f ? ea - eb : (b <= 0.0f ? eb - ea : straddling);
}

// e^{-x} I0(x) for x >= 0, Abramowitz & Stegun 9.8.1 / 9.8.2 (relative error below 2e-7).
float hs_bessel_i0e(float x) {
    if (x < 3.75f) {
        float t = hs_sqr(x / 3.75f);
        float i0 = 1.0f + t * (3.5156229f + t * (3.0899424f + t * (1.2067492f +
                   t * (0.2659732f + t * (0.0360768f + t * 0.0045813f)))));
        return i0 * exp(-x);
    }
    float t = 3.75f / x;
    float p = 0.39894228f + t * (0.01328592f + t * (0.00225319f + t * (-0.00157565f +
              t * (0.00916281f + t * (-0.02057706f + t * (0.02635537f + t * (-0.01647633f +
              t * 0.00392377f)))))));
    return p * inversesqrt(x);
}

// e^{-x} I1(x) for x >= 0, Abramowitz & Stegun 9.8.3 / 9.8.4.
float hs_bessel_i1e(float x) {
    if (x < 3.75f) {
        float t = hs_sqr(x / 3.75f);
        float i1 = x * (0.5f + t * (0.87890594f + t * (0.51498869f + t * (0.15084934f +
                   t * (0.02658733f + t * (0.00301532f + t * 0.00032411f))))));
        return i1 * exp(-x);
    }
    float t = 3.75f / x;
    float p = 0.39894228f + t * (-0.03988024f + t * (-0.00362018f + t * (0.00163801f +
              t * (-0.01031555f + t * (0.02282967f + t * (-0.02895312f + t * (0.01787654f -
              t * 0.00420059f)))))));
    return p * inversesqrt(x);
}

#endif
