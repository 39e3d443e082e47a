// Xu's 1D Gaussian, its products and the m-interval piecewise-linear product integral (seed §3.2).
#include <gtest/gtest.h>

#include <cmath>

#include "mirror_test_util.h"

namespace hairshade {
namespace {

using test::integrate;

TEST(Gaussian, UnitAreaWithStandardDeviationLambdaOverSqrt2) {
    double area = integrate([](double x) { return sl::hs_gu(float(x), 0.3f, 0.2f); }, -3.0, 3.0);
    EXPECT_NEAR(area, 1.0, 1e-6);
    double var = integrate([](double x) { return (x - 0.3) * (x - 0.3) * sl::hs_gu(float(x), 0.3f, 0.2f); }, -3.0, 3.0);
    EXPECT_NEAR(std::sqrt(var), 0.2 / std::sqrt(2.0), 1e-5);
}

TEST(Gaussian, ProductIsScaledGaussian) {
    sl::HsGauss1D g = sl::hs_gu_product(0.2f, 0.3f, -0.4f, 0.5f);
    for (double x = -1.5; x <= 1.5; x += 0.1) {
        double lhs = sl::hs_gu(float(x), 0.2f, 0.3f) * sl::hs_gu(float(x), -0.4f, 0.5f);
        double rhs = g.scale * sl::hs_gu(float(x), g.mu, g.lambda);
        EXPECT_NEAR(lhs, rhs, 1e-5 * std::max(1.0, lhs));
    }
}

TEST(Gaussian, LinearIntegralMatchesQuadrature) {
    for (double mu : {-1.0, 0.0, 0.7}) {
        for (double lambda : {0.05, 0.3, 1.2}) {
            double a = -0.5, b = 0.9, slope = 1.7, intercept = -0.3;
            double numeric = integrate(
                [&](double x) { return sl::hs_gu(float(x), float(mu), float(lambda)) * (slope * x + intercept); }, a,
                b);
            double closed = sl::hs_gu_linear_integral(float(a), float(b), float(mu), float(lambda), float(slope),
                                                      float(slope * a + intercept));
            EXPECT_NEAR(closed, numeric, 2e-6) << "mu " << mu << " lambda " << lambda;
        }
    }
}

// The m-interval quadrature of g^u(x; mu, lambda) f(x) over [-pi/2, pi/2] for f = cos^2 x (the shape of
// the hair integrand's cos^2 theta_i factor) against direct integration.
double quadrature_error(float mu, float lambda, int m) {
    sl::HsQuadrature q = sl::hs_quadrature_points(mu, lambda, m);
    for (int s = 0; s <= q.m; ++s) q.f[s] = glm::vec3(std::cos(q.x[s]) * std::cos(q.x[s]));
    double approx = sl::hs_piecewise_linear_gauss(q, mu, lambda).x;
    double exact = integrate([&](double x) { return sl::hs_gu(float(x), mu, lambda) * std::cos(x) * std::cos(x); },
                             -kPi / 2, kPi / 2);
    return std::abs(approx - exact) / std::max(exact, 1e-6);
}

TEST(Gaussian, TailIntegralKeepsRelativePrecision) {
    // both ends 5 to 6 widths out: erf(b) - erf(a) would cancel to nothing in float
    double closed = sl::hs_gu_linear_integral(1.0f, 1.2f, 0.0f, 0.2f, 0.0f, 1.0f);
    double exact = 0.5 * (std::erfc(5.0) - std::erfc(6.0));
    EXPECT_NEAR(closed / exact, 1.0, 1e-2); // measured 0.7%: the erfc approximation in its far tail
}

TEST(Gaussian, PiecewiseLinearQuadratureConvergesWithIntervals) {
    // narrow lobes (the product of a light and a longitudinal lobe): m = 4 is within 2%, more helps
    EXPECT_LT(quadrature_error(0.3f, 0.15f, 4), 0.02);
    EXPECT_LT(quadrature_error(0.3f, 0.15f, 8), quadrature_error(0.3f, 0.15f, 2));
    EXPECT_LT(quadrature_error(-0.8f, 0.1f, 4), 0.02);
}

TEST(Gaussian, QuadraturePointsStayInsideAndSorted) {
    // centres near and beyond the pole (DESIGN §4.9)
    for (float mu : {-2.5f, -1.5f, 0.0f, 1.5f, 1.6f, 3.0f}) {
        for (int m : {1, 2, 3, 4, 8}) {
            sl::HsQuadrature q = sl::hs_quadrature_points(mu, 0.4f, m);
            ASSERT_EQ(q.m, m);
            EXPECT_FLOAT_EQ(q.x[0], -float(kPi / 2));
            EXPECT_FLOAT_EQ(q.x[m], float(kPi / 2));
            for (int s = 0; s < m; ++s) EXPECT_LE(q.x[s], q.x[s + 1]) << "mu " << mu << " m " << m;
            for (int s = 1; s < m; ++s) EXPECT_LT(std::abs(q.x[s]), kPi / 2);
        }
    }
    // m out of range is clamped, never overruns the arrays
    EXPECT_EQ(sl::hs_quadrature_points(0.0f, 0.4f, 50).m, sl::HS_MAX_INTERVALS);
    EXPECT_EQ(sl::hs_quadrature_points(0.0f, 0.4f, 0).m, 1);
}

} // namespace
} // namespace hairshade
