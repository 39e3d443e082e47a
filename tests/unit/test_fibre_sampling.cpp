// The path tracer's fibre sampler, in the manner of pbrt's hair tests: with sigma_a = 0 the sampled albedo
// matches the numerically integrated one, the importance-sampled estimate matches uniform sampling, and the
// sample weights stay finite.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "glsl_mirror.h"
#include "pathtrace/fibre_sampling.h"
#include "pathtrace/random.h"
#include "reference/adaptive_quadrature.h"
#include "scattering/marschner.h"

namespace hairshade {
namespace {

constexpr double kPiD = 3.14159265358979323846;
const glm::vec3 kTangent(1.0f, 0.0f, 0.0f), kMajor(0.0f, 1.0f, 0.0f); // world = the fibre frame

glm::dvec3 direction(double theta, double phi) { return fiber_direction(theta, phi); }

// The albedo rho(wo) = int S(wi, wo) cos theta_i d omega_i (channel c), by nested adaptive Gauss-Kronrod
// quadrature with break points at the lobes' features (as the reference integrator places them).
double integrated_albedo(const FiberParams& p, double theta_o, double phi_o, int c) {
    const sl::HsFiber f = sl::hs_fiber_from(p);
    const glm::vec3 wo(direction(theta_o, phi_o));
    std::vector<double> theta_breaks;
    for (int lobe = 0; lobe < 3; ++lobe)
        for (double k : {0.0, -1.0, 1.0, -3.0, 3.0})
            theta_breaks.push_back(2.0 * sl::hs_lobe_alpha(f, lobe) - theta_o + k * 2.0 * sl::hs_lobe_beta(f, lobe));
    QuadratureSettings inner, outer;
    inner.rel_tol = 1e-6, outer.rel_tol = 1e-5;
    inner.max_pieces = outer.max_pieces = 2000;
    auto at_theta = [&](double theta_i) {
        const float sin_td = float(std::sin(0.5 * (theta_o - theta_i)));
        const float eta1 = sl::hs_bravais_eta1(f.eta, sin_td);
        const double tt_edge = 2.0 * std::asin(std::min(1.0, 1.0 / double(eta1)));
        const double phi_c = std::abs(sl::hs_caustic(eta1, f).phi);
        std::vector<double> breaks = {0.0, tt_edge - kPiD, kPiD - tt_edge};
        for (double s : {-1.0, 1.0})
            for (double k : {0.0, -1.0, 1.0, -3.0, 3.0}) breaks.push_back(s * phi_c + k * f.w_c);
        // phi = phi_o - phi_i over one period
        auto integrand = [&](double phi) {
            const glm::vec3 wi(direction(theta_i, phi_o - phi));
            const sl::HsLobes s = sl::hs_marschner(wi, wo, f);
            const double cos_i = std::cos(theta_i);
            return Values<1>{cos_i * cos_i * double(s.R[c] + s.TT[c] + s.TRT[c])};
        };
        return integrate_adaptive<1>(integrand, -kPiD, kPiD, breaks, inner);
    };
    return integrate_adaptive<1>(at_theta, -0.5 * kPiD, 0.5 * kPiD, theta_breaks, outer)[0];
}

// The mean of the sampler's weights S cos theta_i / pdf over n samples (a failed sample weighs 0).
glm::dvec3 sampled_albedo(const FibreScattering& fs, int n, uint64_t seed) {
    Rng rng(seed, 7);
    glm::dvec3 sum(0.0);
    for (int i = 0; i < n; ++i) {
        FibreSample s;
        if (fs.sample(rng, s)) sum += glm::dvec3(s.weight);
    }
    return sum / double(n);
}

TEST(FibreSampling, WithoutAbsorptionTheSampledAlbedoMatchesTheIntegratedOne) {
    FiberParams p;
    p.sigma_a = {0.0, 0.0, 0.0};
    for (double theta_deg : {-50.0, 0.0, 35.0, 70.0}) {
        SCOPED_TRACE(theta_deg);
        const double theta_o = theta_deg * kPiD / 180.0, phi_o = 0.7;
        const double integrated = integrated_albedo(p, theta_o, phi_o, 0);
        const FibreScattering fs(p, glm::vec4(1.0f), glm::vec3(1.0f), kTangent, kMajor,
                                 glm::vec3(direction(theta_o, phi_o)));
        const glm::dvec3 sampled = sampled_albedo(fs, 200000, 11);
        std::printf("theta_o %5.1f deg: albedo integrated %.5f, sampled %.5f (%.3f%%)\n", theta_deg, integrated,
                    sampled.x, 100.0 * (sampled.x / integrated - 1.0));
        EXPECT_GT(integrated, 0.3); // sigma_a = 0: most of the light is scattered
        EXPECT_NEAR(sampled.x / integrated, 1.0, 0.01);
        EXPECT_DOUBLE_EQ(sampled.x, sampled.y); // grey without absorption
    }
}

// What the CLI's note on energy gain reads: above 1 without absorption (the model's gain), below 1 for
// black hair, and the same numbers on every call.
TEST(FibreSampling, AlbedoIsAboveOneWithoutAbsorptionAndBelowForBlackHair) {
    FiberParams clear, black;
    clear.sigma_a = {0.0, 0.0, 0.0};
    black.sigma_a = {3.35, 5.58, 10.96}; // eumelanin 8
    const glm::dvec3 a = fibre_albedo(clear, 0.3), b = fibre_albedo(black, 0.3);
    std::printf("albedo at theta_o 0.3: clear %.3f, black (%.3f %.3f %.3f)\n", a.x, b.x, b.y, b.z);
    EXPECT_GT(a.x, 1.5);
    EXPECT_LT(a.x, 2.2);
    EXPECT_LT(b.x, 0.3);
    EXPECT_EQ(fibre_albedo(clear, 0.3).x, a.x);
}

// shading.energy_conserving's gains of 1/2 (M_p with unit area over theta_i): the albedo halves. Without
// absorption it is 0.67-1.08 where the path tracer's note looks (theta_o -60 .. 60 degrees; the seed's
// 1.6-2.0), 0.93 on average over those angles, so that a path's throughput no longer grows from one
// scattering to the next. The excess past theta_o = +30 degrees (1.08 at +60) is not M_p's area but N_p's
// and 1/cos^2 theta_d's across the lobe's width in theta_i (the bound pins it).
TEST(FibreSampling, EnergyConservingGainsKeepTheAlbedoNearOrBelowOne) {
    FiberParams clear;
    clear.sigma_a = {0.0, 0.0, 0.0};
    const glm::vec3 half(0.5f);
    EXPECT_DOUBLE_EQ(fibre_albedo(clear, 0.3, half).x, 0.5 * fibre_albedo(clear, 0.3).x);
    double top = 0.0, mean = 0.0;
    for (double deg = -60.0; deg <= 60.0; deg += 15.0) {
        const double a = fibre_albedo(clear, deg * 3.14159265358979 / 180.0, half).x;
        std::printf("energy conserving albedo without absorption at theta_o %+.0f deg: %.3f\n", deg, a);
        top = std::max(top, a);
        mean += a / 9.0;
    }
    EXPECT_LE(top, 1.1);  // measured 1.078 at +60 degrees
    EXPECT_LE(mean, 1.0); // measured 0.925
    EXPECT_GT(mean, 0.8); // most of the light still scattered: halved, not absorbed
}

TEST(FibreSampling, ImportanceSampledEstimateMatchesUniformSampling) {
    FiberParams p; // brown
    const double theta_o = 20.0 * kPiD / 180.0, phi_o = -0.4;
    const glm::vec3 wo(direction(theta_o, phi_o));
    const FibreScattering fs(p, glm::vec4(1.0f), glm::vec3(1.0f), kTangent, kMajor, wo);
    const glm::dvec3 sampled = sampled_albedo(fs, 200000, 3);
    // uniform over the sphere: pdf 1 / (4 pi); and the sampler's pdf integrates to its acceptance rate
    Rng rng(5, 1);
    glm::dvec3 uniform(0.0);
    double pdf_integral = 0.0;
    const int n = 400000;
    for (int i = 0; i < n; ++i) {
        const float z = 1.0f - 2.0f * rng.uniform(), a = 2.0f * float(kPiD) * rng.uniform();
        const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        const glm::vec3 wi(r * std::cos(a), r * std::sin(a), z);
        uniform += glm::dvec3(fs.eval(wi)) * (4.0 * kPiD);
        pdf_integral += double(fs.pdf(wi)) * 4.0 * kPiD;
    }
    uniform /= double(n);
    pdf_integral /= double(n);
    Rng rng2(9, 2);
    int accepted = 0;
    for (int i = 0; i < 100000; ++i) {
        FibreSample s;
        accepted += fs.sample(rng2, s) ? 1 : 0;
    }
    std::printf("brown, theta_o 20 deg: sampled (%.4f %.4f %.4f), uniform (%.4f %.4f %.4f); pdf integral %.4f, "
                "acceptance %.4f\n",
                sampled.x, sampled.y, sampled.z, uniform.x, uniform.y, uniform.z, pdf_integral, accepted / 1e5);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sampled[c] / uniform[c], 1.0, 0.05) << "channel " << c;
    EXPECT_NEAR(pdf_integral, accepted / 1e5, 0.03);
}

TEST(FibreSampling, WeightsAreFiniteOverAMillionSamples) {
    Rng rng(2024, 3);
    long bad = 0, failed = 0, total = 0;
    double largest = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int set = 0; set < 1000; ++set) {
        FiberParams p;
        p.eta = 1.3 + 0.9 * rng.uniform(); // both sides of eta' = 2
        p.alpha_R_deg = -10.0 * rng.uniform();
        p.beta_R_deg = 2.0 + 13.0 * rng.uniform();
        for (double& s : p.sigma_a) s = rng.uniform() < 0.2 ? 0.0 : 5.0 * rng.uniform();
        p.eccentricity = rng.uniform() < 0.5 ? 1.0 : 0.85 + 0.15 * rng.uniform();
        const float z = 1.0f - 2.0f * rng.uniform(), a = 6.2831853f * rng.uniform();
        const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
        const glm::vec3 wo(z, r * std::cos(a), r * std::sin(a)); // theta_o over the whole sphere, grazing too
        const FibreScattering fs(p, glm::vec4(1.0f), glm::vec3(1.0f), kTangent, kMajor, wo);
        for (int i = 0; i < 1000; ++i, ++total) {
            FibreSample s;
            if (!fs.sample(rng, s)) {
                ++failed;
                continue;
            }
            const bool ok = std::isfinite(s.pdf) && s.pdf > 0.0f && std::isfinite(s.weight.x) &&
                            std::isfinite(s.weight.y) && std::isfinite(s.weight.z) && s.weight.x >= 0.0f &&
                            s.weight.y >= 0.0f && s.weight.z >= 0.0f;
            if (!ok) ++bad;
            largest = std::max(largest, double(std::max(s.weight.x, std::max(s.weight.y, s.weight.z))));
        }
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%ld samples: %ld outside the sphere, %ld not finite or negative; largest weight %.3g (%.0f ms)\n",
                total, failed, bad, largest, ms);
    EXPECT_EQ(total, 1000000);
    EXPECT_EQ(bad, 0);
    EXPECT_LT(failed, total / 4);
}

} // namespace
} // namespace hairshade
