// 1D Gaussians in Xu's form and the m-interval piecewise-linear Gaussian product integral (seed §3.2).
#ifndef HS_GAUSSIAN_GLSL
#define HS_GAUSSIAN_GLSL
#include "hs_special.glsl"

// Xu's unit-area Gaussian g^u(x; mu, lambda) = exp(-(x-mu)^2/lambda^2) / (sqrt(pi) lambda);
// its standard deviation is lambda/sqrt(2) (seed §3, corrected in DESIGN §4.4).
float hs_gu(float x, float mu, float lambda) {
    return exp(-hs_sqr((x - mu) / lambda)) / (HS_SQRT_PI * lambda);
}

// g^u(x; mu1, l1) g^u(x; mu2, l2) = scale * g^u(x; mu, lambda).
struct HsGauss1D {
    float scale;
    float mu;
    float lambda;
};

HsGauss1D hs_gu_product(float mu1, float l1, float mu2, float l2) {
    float s2 = l1 * l1 + l2 * l2;
    HsGauss1D g;
    g.mu = (mu1 * l2 * l2 + mu2 * l1 * l1) / s2;
    g.lambda = l1 * l2 * inversesqrt(s2);
    g.scale = hs_gu(mu1, mu2, sqrt(s2));
    return g;
}

// Closed form of the integral over [a, b] of g^u(x; mu, lambda) (f_a + slope (x - a)), for RGB lines
// sharing the interval   seed §3.2
vec3 hs_gu_linear_integral_rgb(float a, float b, float mu, float lambda, vec3 slope, vec3 f_a) {
    float ta = (a - mu) / lambda;
    float tb = (b - mu) / lambda;
    float mass = 0.5f * hs_erf_difference(ta, tb);
    float first_moment = lambda / (2.0f * HS_SQRT_PI) * (exp(-ta * ta) - exp(-tb * tb)); // of (x - mu)
    return (f_a + slope * (mu - a)) * mass + slope * first_moment;
}

float hs_gu_linear_integral(float a, float b, float mu, float lambda, float slope, float f_a) {
    return hs_gu_linear_integral_rgb(a, b, mu, lambda, vec3(slope), vec3(f_a)).x;
}

const int HS_MAX_INTERVALS = 8;

// Sample points and RGB values of f for the piecewise-linear product integral over [-pi/2, pi/2].
struct HsQuadrature {
    int m;
    float x[HS_MAX_INTERVALS + 1];
    vec3 f[HS_MAX_INTERVALS + 1];
};

// The end points -pi/2, pi/2 and m-1 points spaced lambda apart around mu, clamped into
// (-pi/2, pi/2) so that they stay sorted   seed §3.2, DESIGN §4.9
HsQuadrature hs_quadrature_points(float mu, float lambda, int m) {
    HsQuadrature q;
    q.m = clamp(m, 1, HS_MAX_INTERVALS);
    float edge = HS_HALF_PI - 1e-4f;
    q.x[0] = -HS_HALF_PI;
    for (int i = 1; i < q.m; ++i) {
        float offset = float(i - 1) - 0.5f * float(q.m - 2);
        q.x[i] = clamp(mu + offset * lambda, -edge, edge);
    }
    q.x[q.m] = HS_HALF_PI;
    for (int i = 0; i <= HS_MAX_INTERVALS; ++i) q.f[i] = vec3(0.0f);
    return q;
}

// Integral of g^u(x; mu, lambda) f(x) over [-pi/2, pi/2], f linear between the samples of q   seed §3.2
vec3 hs_piecewise_linear_gauss(HsQuadrature q, float mu, float lambda) {
    vec3 sum = vec3(0.0f);
    for (int s = 0; s < q.m; ++s) {
        float x0 = q.x[s];
        float x1 = q.x[s + 1];
        float width = x1 - x0;
        if (width <= 1e-7f) continue;
        sum += hs_gu_linear_integral_rgb(x0, x1, mu, lambda, (q.f[s + 1] - q.f[s]) / width, q.f[s]);
    }
    return sum;
}

#endif
