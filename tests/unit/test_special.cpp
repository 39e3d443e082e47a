// The shader's erf and scaled Bessel functions against the C++ standard library.
#include <gtest/gtest.h>

#include <cmath>

#include "mirror_test_util.h"

namespace hairshade {
namespace {

TEST(Special, ErfMatchesStdErf) {
    double worst = 0.0;
    for (double x = -6.0; x <= 6.0; x += 0.01) worst = std::max(worst, std::abs(sl::hs_erf(float(x)) - std::erf(x)));
    EXPECT_LT(worst, 3e-7);
}

TEST(Special, ErfcAndErfDifferenceKeepTheTail) {
    for (double x = 0.0; x <= 9.0; x += 0.05)
        EXPECT_NEAR(sl::hs_erfc_positive(float(x)), std::erfc(x), 1.5e-7 + 2e-6 * std::erfc(x)) << x;
    // A&S 7.1.26 in its erfc form is 0.3% off here (values of 1e-8), where 1 - erf would lose all digits
    EXPECT_NEAR(sl::hs_erf_difference(4.0f, 4.5f) / (std::erfc(4.0) - std::erfc(4.5)), 1.0, 5e-3);
    EXPECT_NEAR(sl::hs_erf_difference(-4.5f, -4.0f) / (std::erfc(4.0) - std::erfc(4.5)), 1.0, 5e-3);
    EXPECT_NEAR(sl::hs_erf_difference(-0.5f, 1.0f), std::erf(1.0) - std::erf(-0.5), 3e-7);
}

TEST(Special, ScaledBesselMatchesStd) {
    double worst0 = 0.0, worst1 = 0.0;
    for (double x = 0.0; x <= 500.0; x += (x < 10.0 ? 0.01 : 0.5)) {
        double i0e = std::cyl_bessel_i(0.0, x) * std::exp(-x);
        double i1e = std::cyl_bessel_i(1.0, x) * std::exp(-x);
        worst0 = std::max(worst0, std::abs(sl::hs_bessel_i0e(float(x)) / i0e - 1.0));
        if (x > 0.0) worst1 = std::max(worst1, std::abs(sl::hs_bessel_i1e(float(x)) / i1e - 1.0));
    }
    EXPECT_LT(worst0, 1e-6);
    EXPECT_LT(worst1, 1e-6);
}

TEST(Special, ScaledBesselIsFiniteForHugeArguments) {
    EXPECT_TRUE(std::isfinite(sl::hs_bessel_i0e(1e12f)));
    EXPECT_GT(sl::hs_bessel_i0e(1e12f), 0.0f);
    EXPECT_FLOAT_EQ(sl::hs_bessel_i0e(0.0f), 1.0f);
}

} // namespace
} // namespace hairshade
