// Constants and host macros shared by every file in glsl/ (compiled as GLSL 4.30 and as C++17 over GLM).
#ifndef HS_COMMON_GLSL
#define HS_COMMON_GLSL

// The C++ mirror defines HS_OUT(T) as T& before including; GLSL uses an out parameter.
#ifndef HS_OUT
#define HS_OUT(T) out T
#endif

const float HS_PI = 3.14159265358979f;
const float HS_TWO_PI = 6.28318530717959f;
const float HS_HALF_PI = 1.57079632679490f;
const float HS_SQRT_PI = 1.77245385090552f;
const float HS_SQRT_TWO_PI = 2.50662827463100f;

// Wraps an angle into [-pi, pi): circular Gaussians are periodic (DESIGN §4.8).
float hs_wrap(float x) { return x - HS_TWO_PI * floor((x + HS_PI) / HS_TWO_PI); }

float hs_sqr(float x) { return x * x; }

// Concentration kappa = 2/lambda^2 of Xu's Gaussians exp(2 (cos d - 1)/lambda^2) on the circle and the
// sphere (seed §3).
float hs_gc_kappa(float lambda) { return 2.0f / (lambda * lambda); }

// sqrt that never sees a slightly negative argument from rounding.
float hs_safe_sqrt(float x) { return sqrt(max(x, 0.0f)); }

// asin that never sees an argument just outside [-1, 1] from rounding. Written through atan because
// Mesa lowers GLSL asin to a short polynomial: with asin, llvmpipe's lobes differed from the C++ mirror
// by up to 3.7e-3 relative (TT alone), with atan they agree to the 1e-3 the GPU tests ask for.
float hs_safe_asin(float x) {
    float c = clamp(x, -1.0f, 1.0f);
    return atan(c, sqrt(max(1.0f - c * c, 0.0f)));
}

// 1 - e^{-y} for y >= 0, accurate for small y (GLSL has no expm1).
float hs_one_minus_exp(float y) { return y < 1e-3f ? y * (1.0f - 0.5f * y) : 1.0f - exp(-y); }

#endif
