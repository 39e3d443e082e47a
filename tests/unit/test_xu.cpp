// Xu's approximation: its pieces against the exact lobes they fit, its accuracy against the reference
// where the method is meant to hold (bounds as measured, scripts/reports/xu_accuracy.md), and NaN-free
// sweeps through the extremes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "approx/xu.h"
#include "mirror_test_util.h"
#include "reference/convolution.h"
#include "scattering/marschner.h"

namespace hairshade {
namespace {

using test::deg;
using test::integrate;

// seed §3: the light factorises exactly, G = g^c(theta_i; theta_j, lambda) g^c(phi_i; phi_j, lambda'),
// lambda' = lambda / sqrt(cos theta_i cos theta_j).
TEST(XuPieces, LightFactorisesIntoLongitudinalAndAzimuthalCircularGaussians) {
    for (double lambda : {0.1, 0.5, 1.5})
        for (double ti : {-1.2, 0.0, 0.7})
            for (double tj : {-0.4, 1.1})
                for (double dphi : {0.0, 0.5, 2.9}) {
                    glm::dvec3 wi = fiber_direction(ti, dphi + 0.3), xi = fiber_direction(tj, 0.3);
                    double g = std::exp(2.0 * (glm::dot(wi, xi) - 1.0) / (lambda * lambda));
                    double kappa = 2.0 / (lambda * lambda);
                    double factored = sl::hs_gc(float(ti), float(tj), float(kappa)) *
                                      sl::hs_gc(float(dphi), 0.0f, float(kappa * std::cos(ti) * std::cos(tj)));
                    EXPECT_NEAR(factored, g, 2e-6 * std::max(g, 1e-3));
                }
}

// seed §3.1 (with DESIGN's standard deviation): M_p(theta_h) = 2 g^u(theta_i; 2 alpha - theta_o, 2 sqrt(2) beta).
TEST(XuPieces, LongitudinalLobeAsGaussianInThetaI) {
    for (double theta_o : {-0.6, 0.2})
        for (double theta_i = -1.5; theta_i <= 1.5; theta_i += 0.1) {
            double m = sl::hs_longitudinal(float(0.5 * (theta_i + theta_o)), -0.13f, 0.12f);
            double g =
                2.0 * sl::hs_gu(float(theta_i), float(2.0 * -0.13 - theta_o), float(2.0 * std::sqrt(2.0) * 0.12));
            EXPECT_NEAR(m, g, 1e-5 * std::max(m, 1.0));
        }
}

TEST(XuPieces, SchlickRMatchesExactNRAtNormalIncidence) {
    // N_R ~ sum_k C_k |cos(phi/2)|^k against the exact N_R at theta_d = 0
    for (double phi = -3.0; phi <= 3.0; phi += 0.25) {
        double c = std::abs(std::cos(0.5 * phi));
        double approx = 0.0;
        for (int k = 0; k < 7; ++k) approx += sl::hs_schlick_coefficient(k, 1.55f, 1.0f) * std::pow(c, k);
        double exact = sl::hs_azimuthal_exact(0, float(phi), 1.55f, 1.55f, glm::vec3(0.0f), 1.55f, 0.0f).x;
        EXPECT_NEAR(approx, exact, 0.1 * exact + 2e-3) << phi;
    }
}

// The light's azimuthal integral of the TT fit against direct integration of the fitted Gaussian, and
// the fit's energy against the exact N_TT's.
TEST(XuPieces, TTFitKeepsPeakAndEnergy) {
    sl::HsFiber f = sl::hs_fiber_from(FiberParams{});
    f.sigma_a = glm::vec3(0.3f);
    sl::HsAzimuthalSample a;
    a.kappa = 0.0f; // a flat light integrates the lobe's whole energy
    a.phi = 0.0f;
    a.phi_sum = 0.0f;
    a.theta_d = 0.2f;
    float sin_td = std::sin(a.theta_d);
    float eta1 = sl::hs_bravais_eta1(f.eta, sin_td), eta2 = sl::hs_bravais_eta2(f.eta, sin_td);
    double exact = integrate(
        [&](double phi) {
            return double(sl::hs_azimuthal_exact(1, float(phi), eta1, eta2, f.sigma_a, f.eta, sin_td).x);
        },
        -kPi, kPi, 1e-8);
    double fit = sl::hs_xu_azimuthal_TT(f, a).x;
    EXPECT_NEAR(fit / exact, 1.0, 5e-3);
}

// The TRT fit's energy against the exact glint-rule N_TRT's. The glint's energy change is hairshade's
// asymptotic estimate (glsl/hs_xu.glsl): measured +8% at eta' = 1.55, -3% at 1.75, -18% at 2.15.
TEST(XuPieces, TRTFitEnergyNearTheGlintRule) {
    const float theta_d[] = {0.0f, 0.6f, 0.9f};
    const double bound[] = {0.10, 0.05, 0.22};
    for (int i = 0; i < 3; ++i) {
        float td = theta_d[i];
        sl::HsFiber f = sl::hs_fiber_from(FiberParams{});
        f.sigma_a = glm::vec3(0.2f);
        sl::HsAzimuthalSample a;
        a.kappa = 0.0f;
        a.phi = 0.0f;
        a.phi_sum = 0.0f;
        a.theta_d = td;
        float sin_td = std::sin(td);
        double exact = integrate(
            [&](double phi) { return double(sl::hs_azimuthal_trt(float(phi), f.eta, sin_td, f).x); }, -kPi, kPi, 1e-6);
        double fit = sl::hs_xu_azimuthal_TRT(f, a).x;
        EXPECT_NEAR(fit / exact, 1.0, bound[i]) << "theta_d " << td;
    }
}

struct Sample {
    FiberParams p;
    glm::dvec3 wo, xi;
    double lambda;
};

// Deterministic samples in the regime where the method is meant to hold: Marschner's Table 1
// parameters, lambda in [0.1, 1], viewer and light within 60 degrees of the normal plane.
std::vector<Sample> valid_regime_samples(int n) {
    std::mt19937 rng(7);
    auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    std::vector<Sample> out;
    for (int i = 0; i < n; ++i) {
        Sample s;
        s.p.alpha_R_deg = u(-10, -5);
        s.p.beta_R_deg = u(5, 10);
        s.p.w_c_deg = u(10, 25);
        s.p.delta_eta = u(0.2, 0.4);
        s.p.eccentricity = u(0.85, 1.0);
        s.p.k_G = u(0.5, 5);
        double level = std::exp(u(std::log(0.05), std::log(5.0)));
        s.p.sigma_a = {0.42 * level, 0.70 * level, 1.37 * level};
        s.wo = fiber_direction(deg(u(-60, 60)), deg(u(-180, 180)));
        s.xi = fiber_direction(deg(u(-60, 60)), deg(u(-180, 180)));
        s.lambda = std::exp(u(std::log(0.1), std::log(1.0)));
        out.push_back(s);
    }
    return out;
}

double luminance(const glm::dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

TEST(XuAccuracy, WithinMeasuredBoundAgainstReference) {
    std::vector<Sample> samples = valid_regime_samples(40);
    std::vector<double> ref_totals, errors;
    std::vector<std::pair<Lobes, Lobes>> results;
    for (const Sample& s : samples) {
        Lobes xu = convolve_xu(s.p, s.wo, s.xi, s.lambda);
        Lobes ref = convolve_reference(s.p, s.wo, s.xi, s.lambda).lobes;
        results.emplace_back(xu, ref);
        ref_totals.push_back(luminance(ref.total()));
    }
    std::vector<double> sorted = ref_totals;
    std::sort(sorted.begin(), sorted.end());
    double floor = 1e-3 * sorted[sorted.size() / 2];
    for (const auto& [xu, ref] : results)
        errors.push_back(std::abs(luminance(xu.total()) - luminance(ref.total())) /
                         std::max(luminance(ref.total()), floor));
    std::sort(errors.begin(), errors.end());
    double median = errors[errors.size() / 2], p90 = errors[size_t(0.9 * double(errors.size()))];
    std::printf("xu vs reference, valid regime, %zu samples: median %.3f, p90 %.3f, max %.3f\n", errors.size(), median,
                p90, errors.back());
    // measured: median 0.031, p90 0.159, max 0.51 (the max is TT leaking outside its azimuthal range)
    EXPECT_LT(median, 0.05);
    EXPECT_LT(p90, 0.22);
}

// Nearly uniform lights (lambda 3 to 8, beyond the report's range): the light's longitudinal width never
// falls below lambda_j. Measured worst total error 0.17 over these samples.
TEST(XuAccuracy, WideLightsStayClose) {
    FiberParams p;
    double worst = 0.0;
    for (double lambda : {3.0, 5.0, 8.0})
        for (double to : {-0.9, 0.0, 0.6})
            for (double tj : {-1.2, 0.3}) {
                glm::dvec3 wo = fiber_direction(to, 0.4), xi = fiber_direction(tj, 2.0);
                double xu = luminance(convolve_xu(p, wo, xi, lambda).total());
                double ref = luminance(convolve_reference(p, wo, xi, lambda).lobes.total());
                worst = std::max(worst, std::abs(xu / ref - 1.0));
            }
    std::printf("xu vs reference, lambda 3..8: worst %.3f\n", worst);
    EXPECT_LT(worst, 0.25);
}

// Needle lights (lambda = 0.01; the fit's narrowest is about 0.008) are as close as lambda = 0.05, the
// narrowest the accuracy report validated: on the same 60 random light and view directions, the summed
// relative L1 of xu's total against the reference was 0.1156 at 0.01, 0.1155 at 0.05 (and 0.0541 at 0.5,
// left out for time). The fit report's jump at N = 128 was not Xu's method but llvmpipe's loop limit.
TEST(XuAccuracy, NarrowLightsStayClose) {
    std::mt19937 rng(3);
    auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    std::vector<std::pair<glm::dvec3, glm::dvec3>> dirs;
    for (int i = 0; i < 60; ++i)
        dirs.push_back({fiber_direction(u(-1, 1), u(-3, 3)), fiber_direction(u(-1, 1), u(-3, 3))});
    FiberParams p;
    auto error_at = [&](double lambda) {
        double l1 = 0.0, total = 0.0;
        for (const auto& [wo, xi] : dirs) {
            double xu = luminance(convolve_xu(p, wo, xi, lambda).total());
            double ref = luminance(convolve_reference(p, wo, xi, lambda).lobes.total());
            l1 += std::abs(xu - ref), total += ref;
        }
        return l1 / total;
    };
    double narrow = error_at(0.01), mid = error_at(0.05);
    std::printf("xu vs reference, 60 samples: relative L1 %.4f at lambda 0.01, %.4f at 0.05\n", narrow, mid);
    EXPECT_LT(narrow, 1.05 * mid);
    EXPECT_LT(narrow, 0.13);
}

TEST(XuAccuracy, MoreIntervalsChangeLittleForSmoothIntegrands) {
    FiberParams p;
    glm::dvec3 wo = fiber_direction(0.2, 0.3), xi = fiber_direction(-0.1, 2.5);
    Lobes m4 = convolve_xu(p, wo, xi, 0.5, 4), m8 = convolve_xu(p, wo, xi, 0.5, 8);
    EXPECT_NEAR(m4.total().g / m8.total().g, 1.0, 0.03);
}

// No NaN or Inf in a sweep through the extremes: theta at +-90 degrees, eta' across 2, beta_R 1..20,
// sigma_a 0..20, a 0.85..1.15, lambda 0.05..2 (DESIGN §4.10).
TEST(XuSweep, FiniteAtTheExtremes) {
    const double thetas[] = {-kPi / 2, -1.55, -0.82, 0.0, 0.8, 1.4, kPi / 2};
    int count = 0;
    for (double beta : {1.0, 20.0})
        for (double sigma : {0.0, 20.0})
            for (double a : {0.85, 1.15})
                for (double lambda : {0.05, 0.6, 2.0}) {
                    FiberParams p;
                    p.beta_R_deg = beta;
                    p.sigma_a = {sigma, sigma, sigma};
                    p.eccentricity = a;
                    for (double to : thetas)
                        for (double tj : thetas)
                            for (double dphi : {0.0, 0.3, kPi}) {
                                Lobes l =
                                    convolve_xu(p, fiber_direction(to, 0.1), fiber_direction(tj, 0.1 + dphi), lambda);
                                ++count;
                                for (int lobe = 0; lobe < 3; ++lobe) {
                                    ASSERT_TRUE(test::finite(l.lobe(lobe)))
                                        << lobe_name(lobe) << " beta " << beta << " sigma " << sigma << " a " << a
                                        << " lambda " << lambda << " to " << to << " tj " << tj;
                                }
                            }
                }
    EXPECT_GT(count, 1000);
}

} // namespace
} // namespace hairshade
