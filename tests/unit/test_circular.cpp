// Circular Gaussians: exact integral (DESIGN §4.7) against quadrature and against Xu's narrow form, the
// exact product integral, and the width-from-energy inversion.
#include <gtest/gtest.h>

#include <cmath>

#include "mirror_test_util.h"
#include "srbf/srbf.h"

namespace hairshade {
namespace {

using test::integrate;

double gc_numeric(double lambda) {
    return integrate([&](double x) { return std::exp(2.0 * (std::cos(x) - 1.0) / (lambda * lambda)); }, -kPi, kPi);
}

TEST(Circular, ExactIntegralMatchesQuadrature) {
    for (double lambda : {0.05, 0.1, 0.3, 0.7, 1.0, 1.5, 2.0, 4.0})
        EXPECT_NEAR(circular_gaussian_integral(lambda) / gc_numeric(lambda), 1.0, 2e-6) << lambda;
    EXPECT_NEAR(circular_gaussian_integral(1.0), 1.9384, 1e-4); // DESIGN §4.7: 1.94 vs 1.77 at lambda = 1
    EXPECT_NEAR(circular_gaussian_integral_narrow(1.0), 1.7725, 1e-4);
}

// Relative excess of the exact integral over sqrt(pi) lambda.
double narrow_gap(double lambda) {
    return circular_gaussian_integral(lambda) / circular_gaussian_integral_narrow(lambda) - 1.0;
}

// Where the two part (measured; docs/measurements.md states these numbers): the narrow form is within 1% up to
// lambda = 0.39, 5% up to 0.79, 10% up to 1.03; the gap peaks near 17% at lambda ~ 1.5.
TEST(Circular, NarrowFormPartsFromExactWhereMeasured) {
    auto crossing = [](double gap) {
        double lo = 0.05, hi = 1.4;
        for (int i = 0; i < 60; ++i) {
            double mid = 0.5 * (lo + hi);
            (narrow_gap(mid) < gap ? lo : hi) = mid;
        }
        return lo;
    };
    EXPECT_NEAR(crossing(0.01), 0.391, 0.005);
    EXPECT_NEAR(crossing(0.05), 0.788, 0.005);
    EXPECT_NEAR(crossing(0.10), 1.028, 0.005);
    EXPECT_NEAR(narrow_gap(1.5), 0.173, 0.005);
    EXPECT_LT(narrow_gap(0.1), 1e-3);
}

TEST(Circular, ProductIntegralIsExact) {
    for (double k1 : {0.0, 0.5, 8.0, 200.0})
        for (double k2 : {0.3, 4.0, 60.0})
            for (double d : {0.0, 0.4, 2.0, 3.1, -5.0}) {
                double numeric = integrate(
                    [&](double x) { return std::exp(k1 * (std::cos(x) - 1.0) + k2 * (std::cos(x - d) - 1.0)); }, -kPi,
                    kPi, 1e-12);
                double closed = sl::hs_gc_product_integral(float(k1), float(k2), float(d));
                EXPECT_NEAR(closed, numeric, 2e-5 * numeric + 1e-30) << k1 << " " << k2 << " " << d;
            }
}

TEST(Circular, KappaForAreaInvertsTheExactIntegral) {
    // lobes down to q = 1e-3 of the circle (0.4 degrees wide) invert to 2e-5; narrower ones to 1e-3
    double worst = 0.0, worst_narrow = 0.0;
    for (double q = 1e-6; q < 0.999; q *= 1.07) {
        float kappa = sl::hs_gc_kappa_for_area(float(q * 2.0 * kPi));
        double err = std::abs(sl::hs_gc_integral(kappa) / (2.0 * kPi) / q - 1.0);
        (q >= 1e-3 ? worst : worst_narrow) = std::max(q >= 1e-3 ? worst : worst_narrow, err);
    }
    EXPECT_LT(worst, 2e-5);
    EXPECT_LT(worst_narrow, 1e-3);
    EXPECT_EQ(sl::hs_gc_kappa_for_area(float(2.0 * kPi)), 0.0f); // wider than flat: flat
    EXPECT_EQ(sl::hs_gc_kappa_for_area(100.0f), 0.0f);
}

TEST(Circular, FitKeepsEnergyExactly) {
    for (float peak : {0.01f, 1.0f, 50.0f})
        for (float energy : {1e-4f, 0.05f, 1.0f, 20.0f}) {
            float amplitude, kappa;
            sl::hs_gc_fit(peak, energy, amplitude, kappa);
            EXPECT_NEAR(amplitude * sl::hs_gc_integral(kappa) / energy, 1.0, 1e-5);
            // the peak is kept unless the lobe would be wider than flat (then amplitude = energy / 2 pi)
            if (energy / peak < 2.0f * float(kPi))
                EXPECT_NEAR(amplitude / peak, 1.0, 2e-3);
            else
                EXPECT_NEAR(amplitude, energy / (2.0 * kPi), 1e-6 * energy);
        }
}

} // namespace
} // namespace hairshade
