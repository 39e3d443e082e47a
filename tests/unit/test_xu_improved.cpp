// xu's improved variant (glsl/hs_xu_improved.glsl) against the reference: its tables, its lobes where the seed
// variant fails (scripts/stability_analysis.md), and its error over Marschner's Table 1 ranges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "approx/xu_tables.h"
#include "glsl_mirror.h"
#include "stability_test_util.h"

namespace hairshade {
namespace {

using test::Cell;
using test::reference_at;
using test::signed_error;
using test::stability_error;

Lobes improved_at(const Cell& c) { return convolve_xu_improved(c.p, c.wo(), c.xi(), c.lambda); }
Lobes seed_at(const Cell& c) { return convolve_xu(c.p, c.wo(), c.xi(), c.lambda); }

// The von Mises partial mass of the C_k grid against direct quadrature between its nodes.
TEST(XuImproved, VonMisesPartialMassTableMatchesQuadrature) {
    double worst = 0.0;
    for (double kappa : {0.0, 0.3, 2.0, 9.0, 40.0})
        for (double x : {0.1, 0.7, 1.5, 2.4, 3.1}) {
            double direct = vm_partial_direct(kappa, x);
            double table = sl::hs_vm_partial(float(kappa), float(x));
            worst = std::max(worst, std::abs(table - direct));
            EXPECT_NEAR(sl::hs_vm_partial(float(kappa), float(-x)), -table, 1e-6);
        }
    std::printf("[ xu improved ] V table: worst |table - direct| %.2e\n", worst);
    EXPECT_LT(worst, 4e-3);
    EXPECT_NEAR(vm_partial_direct(0.0, 1.0), 1.0 / (2.0 * kPi), 1e-9); // flat: x / 2 pi
    EXPECT_NEAR(vm_partial_direct(5.0, kPi), 0.5, 1e-9);
}

// R's least-squares C_k reproduce the exact N_R where Schlick's are 6-36% low: within 3% pointwise up to
// theta_d 60; beyond, the exact parallel term's total reflection puts a kink in F that a quintic in cos(phi/2)
// cannot follow pointwise (measured: up to 33% at theta_d 70, phi 0, eta 1.3; the fit is least squares,
// so what a light integrates stays close: scripts/reports/xu_accuracy.md).
TEST(XuImproved, FittedRMatchesTheExactNR) {
    double worst = 0.0, worst_grazing = 0.0;
    for (double eta : {1.3, 1.55, 1.8})
        for (double td_deg : {0.0, 40.0, 70.0, 85.0})
            for (double phi_deg : {0.0, 60.0, 120.0, 170.0}) {
                double td = td_deg * kPi / 180.0, phi = phi_deg * kPi / 180.0, c[6];
                r_fit_direct(eta, td, c);
                double x = std::cos(0.5 * phi), fit = 0.0, pw = 1.0;
                for (int j = 0; j < 6; ++j, pw *= x) fit += 0.25 * c[j] * pw * x;
                float sin_td = float(std::sin(td));
                double exact =
                    sl::hs_azimuthal_exact(0, float(phi), sl::hs_bravais_eta1(float(eta), sin_td),
                                           sl::hs_bravais_eta2(float(eta), sin_td), glm::vec3(0.0f), float(eta), sin_td)
                        .x;
                double e = std::abs(fit - exact) / std::max(exact, 0.01 * 0.25);
                (td_deg <= 60.0 ? worst : worst_grazing) = std::max(td_deg <= 60.0 ? worst : worst_grazing, e);
            }
    std::printf("[ xu improved ] R fit: worst relative error %.4f (theta_d <= 60), %.4f (70, 85)\n", worst,
                worst_grazing);
    EXPECT_LT(worst, 0.03);
    EXPECT_LT(worst_grazing, 0.36);
}

// The seed variant's failure regions (tests/unit/test_stability_regions.cpp pins the seed's bands): the
// improved variant at the same cells, each pinned to the band measured when this test was written.
TEST(XuImproved, SeedFailureCellsAreWithinFewPercent) {
    struct Case {
        const char* what;
        Cell c;
        double limit;
    };
    FiberParams clear;
    clear.sigma_a = {0.0, 0.0, 0.0};
    const Case cases[] = {
        {"TT's forbidden azimuths (seed +78%)", {FiberParams{}, 20, -10, 60, 0.1}, 0.02},
        {"TT's edge (seed +35% here)", {FiberParams{}, 20, -10, 100, 0.03}, 0.20}, // +15% (+29% with support H)
        {"clear hair, TT's forbidden azimuths (seed +76%)", {clear, 20, -10, 60, 0.3}, 0.05}, // +3.2%
        {"light on the pole (seed -43%)", {FiberParams{}, 0, 90, 0, 0.5}, 0.03},
        {"viewer on the fibre axis (seed -56%)", {FiberParams{}, 89.5, -80, 90, 0.3}, 0.2}, // +4.2%
        {"far tail of a wide light (seed -90%)", {FiberParams{}, 60, 60, 180, 0.5}, 0.10},
    };
    for (const Case& k : cases) {
        Lobes ref = reference_at(k.c);
        double seed = signed_error(seed_at(k.c), ref), improved = signed_error(improved_at(k.c), ref);
        std::printf("[ xu improved ] %-48s seed %+.4f improved %+.4f\n", k.what, seed, improved);
        EXPECT_LT(std::abs(improved), k.limit) << k.what;
        EXPECT_LT(std::abs(improved), 0.9 * std::abs(seed)) << k.what;
    }
}

// The improved variant's former failure (scripts/stability_analysis.md): the viewer near the fibre axis. R's lobe
// centre 2 alpha_R - theta_o lies beyond the far pole, and as theta_o -> 90 the factor cos^2 theta_i / cos^2 theta_d
// falls to zero only in a layer of width 90 - theta_o next to that pole. Newton's peak landed in the layer, the
// Gauss-Hermite rule took the layer's width and lost the bulk of the product's mass: -97% and +138% on the axis,
// -66% to -92% for a wide light from 89 degrees on. Now, when the rule's far node lies beyond the far pole and the
// viewer is within 0.1 rad of the axis, a Gauss-Laguerre rule about the pole integrates the one-sided product
// (hs_xu_lobe_improved). Measured: +1.5% and +1.4% on the axis, +2.3% a degree off, +2.1% to +2.9% for the wide
// light at 89 and within 2.1% at 85 (it was within 6%).
TEST(XuImproved, ViewerOnTheFibreAxisIsWithinAFewPercent) {
    const Cell on_axis{FiberParams{}, 90, -90, 0, 0.1}, across{FiberParams{}, 90, -80, 90, 0.3};
    const Cell near_axis{FiberParams{}, 89, -80, 90, 0.3};
    double a = signed_error(improved_at(on_axis), reference_at(on_axis));
    double b = signed_error(improved_at(across), reference_at(across));
    double c = signed_error(improved_at(near_axis), reference_at(near_axis));
    std::printf("[ xu improved ] on the fibre axis: %+.4f, %+.4f; one degree off: %+.4f\n", a, b, c);
    EXPECT_LT(std::abs(a), 0.05);
    EXPECT_LT(std::abs(b), 0.05);
    EXPECT_LT(std::abs(c), 0.05);
    for (double xi : {-60.0, 0.0, 60.0}) {
        const Cell wide_near{FiberParams{}, 89, xi, 180, 1.0}, wide_valid{FiberParams{}, 85, xi, 180, 1.0};
        double near = signed_error(improved_at(wide_near), reference_at(wide_near));
        double valid = signed_error(improved_at(wide_valid), reference_at(wide_valid));
        std::printf("[ xu improved ] lambda 1 from theta_xi %+.0f: %+.4f at theta_o 89, %+.4f at 85\n", xi, near,
                    valid);
        EXPECT_LT(std::abs(near), 0.05) << xi;
        EXPECT_LT(std::abs(valid), 0.05) << xi;
    }
}

// TRT where eta' > 2 (no caustic): N_TRT spans |phi| <= pi - 4 asin(1/eta') with a sharp peak at phi = 0 and broad
// shoulders, and the seed's centre lobe, through that peak and the energy, is far too narrow for them. The case
// traced in docs/rendering.md (the report's second-worst TRT sample, an elliptical fibre whose eta* is 1.96 there,
// as a circular fibre of that eta: eta' 2.29 at theta_d 35 degrees): TRT over the exact at dphi 55 degrees was
// 0.039 (the seed's fit 0.057); with the exact lobe's standard deviation as its width, 0.64; at 35 degrees 0.40 ->
// 1.04.
TEST(XuImproved, TrtBeyondEtaPrimeTwoKeepsItsShoulders) {
    FiberParams p;
    p.eta = 1.9609;
    p.alpha_R_deg = -8.3694;
    p.beta_R_deg = 5.1585;
    p.w_c_deg = 10.1821;
    p.delta_eta = 0.2814;
    p.k_G = 2.0848;
    p.sigma_a = {0.42 * 1.1802, 0.70 * 1.1802, 1.37 * 1.1802};
    auto trt_ratio = [&](double dphi, bool seed_variant) {
        Cell c{p, 58.6137, -11.1484, dphi, 0.0621518};
        Lobes fast = seed_variant ? seed_at(c) : improved_at(c);
        return test::luminance(fast.TRT) / test::luminance(reference_at(c).TRT);
    };
    double shoulder = trt_ratio(55.1, false), near = trt_ratio(35.1, false), seed = trt_ratio(55.1, true);
    std::printf("[ xu improved ] TRT beyond eta' 2 over the exact: 55 deg %.3f (seed %.3f), 35 deg %.3f\n", shoulder,
                seed, near);
    EXPECT_GT(shoulder, 0.45);
    EXPECT_LT(shoulder, 1.2);
    EXPECT_GT(near, 0.8);
    EXPECT_LT(near, 1.3);
    EXPECT_LT(seed, 0.1); // the seed variant's fit keeps the narrow lobe
}

// Over Marschner's Table 1 ranges (scripts/xu_accuracy_report.py's draws, fewer of them): the improved
// variant's median and 95th percentile of the total error, pinned to what was measured here (96 samples: median
// 0.69%, p95 10.1%; seed 6.9%, 27%; on the report's 1,500 samples 0.57% and 8.5%), and well below the seed's.
TEST(XuImproved, TableOneRangesMedianAndP95) {
    std::mt19937 rng(7);
    auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    std::vector<double> seed, improved;
    for (int set = 0; set < 12; ++set) {
        FiberParams p;
        p.eta = u(1.5, 1.6);
        p.alpha_R_deg = u(-10, -5);
        p.beta_R_deg = u(5, 10);
        p.w_c_deg = u(10, 25);
        p.delta_eta = u(0.2, 0.4);
        p.eccentricity = u(0.85, 1.0);
        p.k_G = u(0.5, 5.0);
        double s = std::exp(u(std::log(0.05), std::log(5.0)));
        p.sigma_a = {0.42 * s, 0.70 * s, 1.37 * s};
        for (int g = 0; g < 8; ++g) {
            Cell c{p, u(-80, 80), u(-80, 80), u(-180, 180), std::exp(u(std::log(0.05), std::log(2.0)))};
            Lobes ref = reference_at(c);
            seed.push_back(stability_error(seed_at(c), ref));
            improved.push_back(stability_error(improved_at(c), ref));
        }
    }
    auto quantile = [](std::vector<double> v, double q) {
        std::sort(v.begin(), v.end());
        return v[size_t(q * double(v.size() - 1))];
    };
    double sm = quantile(seed, 0.5), s95 = quantile(seed, 0.95), im = quantile(improved, 0.5),
           i95 = quantile(improved, 0.95);
    std::printf("[ xu improved ] %zu samples: seed median %.4f p95 %.4f; improved median %.4f p95 %.4f\n", seed.size(),
                sm, s95, im, i95);
    EXPECT_LT(im, 0.015);
    EXPECT_LT(i95, 0.12);
    EXPECT_LT(im, 0.4 * sm);
    EXPECT_LT(i95, s95);
}

} // namespace
} // namespace hairshade
