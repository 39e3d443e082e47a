// Fitting Gaussian SRBFs to environment maps: known lights recovered, determinism, error against N, bad N.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "image/env_map.h"
#include "input_error.h"
#include "srbf/srbf_lights.h"
#include "image/env_sampling.h"
#include "fit/fit.h"

namespace hairshade {
namespace {

constexpr double kDegrees = 57.29577951308232;

SrbfLight light(glm::vec3 xi, float lambda, glm::vec3 L) { return {glm::normalize(xi), lambda, L}; }

// Four distinct lights, narrow to wide, of different colours.
std::vector<SrbfLight> known_lights() {
    return {light({0.3f, 0.8f, -0.5f}, 0.2f, {8.0f, 6.0f, 4.0f}), light({-0.7f, 0.2f, 0.4f}, 0.4f, {1.0f, 2.0f, 3.0f}),
            light({0.5f, -0.3f, 0.8f}, 0.6f, {2.0f, 1.0f, 0.5f}),
            light({-0.2f, -0.9f, -0.3f}, 0.8f, {0.5f, 0.7f, 0.3f})};
}

EnvironmentMap map_of(const std::vector<SrbfLight>& lights, int width, const std::string& name) {
    EnvironmentMap map;
    map.radiance = equirect_image([&](const glm::vec3& w) { return srbf_radiance(lights, w); }, width, width / 2);
    map.source = name;
    return map;
}

// The bundled studio map when it is there, else many blobs of different sizes and colours over a dim sky
// gradient: maps with structure at every N.
EnvironmentMap structured_map(int width) {
    std::vector<SrbfLight> blobs;
    for (int i = 0; i < 24; ++i) {
        const float y = 1.0f - (2.0f * i + 1.0f) / 24.0f, r = std::sqrt(1.0f - y * y), a = 2.39996f * i;
        const float lambda = 0.08f + 0.04f * float(i % 5);
        const glm::vec3 colour(1.0f + float(i % 3), 1.0f + float((i + 1) % 4), 1.0f + float((i + 2) % 2));
        blobs.push_back(light({r * std::cos(a), y, r * std::sin(a)}, lambda, colour * (1.0f + float(i % 7))));
    }
    EnvironmentMap map;
    map.radiance = equirect_image(
        [&](const glm::vec3& w) { return srbf_radiance(blobs, w) + glm::vec3(0.2f, 0.3f, 0.5f) * (1.0f + 0.5f * w.y); },
        width, width / 2);
    map.source = "structured";
    return map;
}

// The angle between two directions, by atan2 (exact for small angles, where acos of a float dot is not).
double angle_deg(const glm::vec3& a, const glm::vec3& b) {
    const glm::dvec3 u = glm::normalize(glm::dvec3(a)), v = glm::normalize(glm::dvec3(b));
    return kDegrees * std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

// The fitted light nearest each true light (each fitted light used once).
std::vector<SrbfLight> matched(const std::vector<SrbfLight>& truth, std::vector<SrbfLight> fitted) {
    std::vector<SrbfLight> out;
    for (const SrbfLight& t : truth) {
        auto best = std::min_element(fitted.begin(), fitted.end(), [&](const SrbfLight& a, const SrbfLight& b) {
            return angle_deg(a.xi, t.xi) < angle_deg(b.xi, t.xi);
        });
        out.push_back(*best);
        fitted.erase(best);
    }
    return out;
}

double relative_error(double value, double truth) { return std::abs(value / truth - 1.0); }

TEST(SrbfFit, RecoversKnownLights) {
    const std::vector<SrbfLight> truth = known_lights();
    SrbfFitOptions options;
    options.lights = int(truth.size());
    const SrbfFitResult fit = fit_srbf_lights(map_of(truth, 256, "known"), options);
    ASSERT_EQ(fit.lights.size(), truth.size());
    const std::vector<SrbfLight> found = matched(truth, fit.lights);
    double worst_angle = 0.0, worst_lambda = 0.0, worst_L = 0.0;
    for (size_t i = 0; i < truth.size(); ++i) {
        worst_angle = std::max(worst_angle, angle_deg(found[i].xi, truth[i].xi));
        worst_lambda = std::max(worst_lambda, relative_error(found[i].lambda, truth[i].lambda));
        for (int c = 0; c < 3; ++c) worst_L = std::max(worst_L, relative_error(found[i].L[c], truth[i].L[c]));
    }
    std::printf("[ recovery ] centres %.3g deg, lambda %.3g, L %.3g (relative); radiance %.3g, diffuse %.3g, "
                "glossy %.3g; %d iterations, %.2f s\n",
                worst_angle, worst_lambda, worst_L, fit.radiance_rel_l2, fit.diffuse_rel_error, fit.glossy_rel_error,
                fit.iterations, fit.seconds);
    EXPECT_LT(worst_angle, 1.0);
    EXPECT_LT(worst_lambda, 0.01);
    EXPECT_LT(worst_L, 0.01);
    EXPECT_LT(fit.radiance_rel_l2, 0.01);
}

TEST(SrbfFit, SameSeedGivesBitIdenticalLights) {
    const EnvironmentMap map = structured_map(128);
    SrbfFitOptions options;
    options.lights = 6;
    options.fit_width = 64;
    options.max_iterations = 30;
    const SrbfFitResult a = fit_srbf_lights(map, options), b = fit_srbf_lights(map, options);
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (size_t i = 0; i < a.lights.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(a.lights[i].xi[k], b.lights[i].xi[k]) << i;
            EXPECT_EQ(a.lights[i].L[k], b.lights[i].L[k]) << i;
        }
        EXPECT_EQ(a.lights[i].lambda, b.lights[i].lambda) << i;
    }
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.radiance_rel_l2, b.radiance_rel_l2);
}

EnvironmentMap studio_or_structured_map() {
    const std::string studio = std::string(HAIRSHADE_SOURCE_DIR) + "/data/envmaps/studio.exr";
    if (std::filesystem::exists(studio)) return load_environment_map(studio);
    return structured_map(256);
}

TEST(SrbfFit, ErrorFallsAsLightsAreAdded) {
    const EnvironmentMap map = studio_or_structured_map();
    double previous = 1e300, previous_fit = 1e300;
    for (int n : {1, 2, 4, 8, 16}) {
        SrbfFitOptions options;
        options.lights = n;
        const SrbfFitResult fit = fit_srbf_lights(map, options);
        std::printf("[ N = %2d ] radiance %.4f (at the fitting resolution %.4f), diffuse %.4f, glossy %.4f; "
                    "%d iterations, %.2f s\n",
                    n, fit.radiance_rel_l2, fit.fit_radiance_rel_l2, fit.diffuse_rel_error, fit.glossy_rel_error,
                    fit.iterations, fit.seconds);
        EXPECT_LE(fit.radiance_rel_l2, previous) << n << " lights, " << map.source;
        EXPECT_LE(fit.fit_radiance_rel_l2, previous_fit) << n << " lights, " << map.source;
        EXPECT_TRUE(std::isfinite(fit.diffuse_rel_error) && std::isfinite(fit.glossy_rel_error)) << n;
        previous = fit.radiance_rel_l2;
        previous_fit = fit.fit_radiance_rel_l2;
    }
}

TEST(SrbfFit, RejectsLightCountsOutsideOneTo128) {
    const EnvironmentMap map = structured_map(32);
    for (int n : {0, -1, 129}) {
        SrbfFitOptions options;
        options.lights = n;
        EXPECT_THROW(fit_srbf_lights(map, options), InputError) << n;
    }
}

// A map with NaN texels that reaches the fit (not through load_environment_map) is refused with the user's way
// out: fit-env's --repair, a scene's lights.repair.
TEST(SrbfFit, RejectsNanTexelsNamingTheRepairOptions) {
    EnvironmentMap map = structured_map(32);
    map.radiance.at(3, 2, 1) = std::nanf("");
    SrbfFitOptions options;
    options.lights = 2;
    try {
        fit_srbf_lights(map, options);
        FAIL() << "a NaN texel was fitted";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("NaN"), std::string::npos) << m;
        EXPECT_NE(m.find("--repair"), std::string::npos) << m;
        EXPECT_NE(m.find("lights.repair"), std::string::npos) << m;
    }
}

// The fit's errors in words: those of the lighting hair sees first, the radiance error said what it is.
TEST(SrbfFit, ErrorSummaryLeadsWithWhatHairSees) {
    SrbfFitResult r;
    r.diffuse_rel_error = 0.026, r.glossy_rel_error = 0.052, r.radiance_rel_l2 = 1.011, r.fit_radiance_rel_l2 = 0.5;
    EXPECT_EQ(fit_error_summary(r), "diffuse error 2.6%, glossy 5.2% (the lighting hair sees); radiance 101.1% (the "
                                    "relative L2 of the map's radiance, dominated by small bright sources such as a "
                                    "sun)");
    EXPECT_NE(fit_error_summary(r, true).find("; 50.0% at the fitting resolution)"), std::string::npos);
}

// The map's texels are means of 2 x 2 samples, the measures' texel means Gauss-Legendre quadratures: they
// differ by about 0.1% (lambda = 0.2, the narrowest light, is 4 texels wide here).
TEST(SrbfFit, PerfectLightsMeasureZeroError) {
    const std::vector<SrbfLight> truth = known_lights();
    const SrbfFitErrors e = measure_srbf_fit(map_of(truth, 128, "known"), truth);
    EXPECT_LT(e.radiance_rel_l2, 2e-3);
    EXPECT_LT(e.diffuse_rel_error, 1e-3);
    EXPECT_LT(e.glossy_rel_error, 1e-3);
    const SrbfFitErrors none = measure_srbf_fit(map_of(truth, 128, "known"), {light({0, 1, 0}, 0.5f, glm::vec3(0.0f))});
    EXPECT_NEAR(none.radiance_rel_l2, 1.0, 1e-12);
    EXPECT_NEAR(none.diffuse_rel_error, 1.0, 1e-12);
}

// The eight Blender maps (bash scripts/extract_blender_hdris.sh; scripts/test.sh extracts them): on each,
// the fitting-resolution radiance error (what the fit minimises) falls from 1 to 4 to 16 lights, the
// diffuse error is lower at 16 than at 1 (not at every step: on interior it rises from 0.26 to 0.34 at
// N = 4, as the radiance fit trades it away), and a refit with the same seed is bit-identical. Fitted on
// 64 x 32 to keep the test short.
TEST(SrbfFitBlender, ErrorFallsWithNOnEveryRealMapAndRefitsAreIdentical) {
    std::filesystem::path dir;
    if (const char* d = std::getenv("HAIRSHADE_HDRI_DIR"); d && *d)
        dir = d;
    else
        dir = std::filesystem::path(std::getenv("HOME") ? std::getenv("HOME") : "/root") / ".cache/hairshade/hdri";
    const char* names[] = {"city", "courtyard", "forest", "interior", "night", "studio", "sunrise", "sunset"};
    for (const char* name : names)
        if (!std::filesystem::exists(dir / (std::string(name) + ".exr")))
            GTEST_SKIP() << "the Blender HDRIs are not in " << dir
                         << "; extract them with: bash scripts/extract_blender_hdris.sh";
    for (const char* name : names) {
        const EnvironmentMap map = load_environment_map((dir / (std::string(name) + ".exr")).string());
        double previous_fit = 1e300, diffuse_at_one = 0.0;
        for (int n : {1, 4, 16}) {
            SrbfFitOptions options;
            options.lights = n;
            options.fit_width = 64;
            const SrbfFitResult fit = fit_srbf_lights(map, options);
            std::printf(
                "[ %-9s] N = %2d: radiance at the fitting resolution %.4f, diffuse %.4f, glossy %.4f (%.2f s)\n", name,
                n, fit.fit_radiance_rel_l2, fit.diffuse_rel_error, fit.glossy_rel_error, fit.seconds);
            EXPECT_LT(fit.fit_radiance_rel_l2, previous_fit) << name << ", " << n << " lights";
            if (n == 1) diffuse_at_one = fit.diffuse_rel_error;
            if (n == 16) {
                EXPECT_LT(fit.diffuse_rel_error, 0.5 * diffuse_at_one) << name;
            }
            previous_fit = fit.fit_radiance_rel_l2;
            if (n == 4 && std::string(name) == "sunset") {
                const SrbfFitResult again = fit_srbf_lights(map, options);
                for (size_t i = 0; i < fit.lights.size(); ++i) {
                    EXPECT_EQ(fit.lights[i].xi, again.lights[i].xi) << i;
                    EXPECT_EQ(fit.lights[i].lambda, again.lights[i].lambda) << i;
                    EXPECT_EQ(fit.lights[i].L, again.lights[i].L) << i;
                }
            }
        }
    }
}

} // namespace
} // namespace hairshade
