// The extremes sweep of issue 18 in the suite: S, xu and table over 10^4 samples each with every parameter
// drawn over its whole valid range and its edges (test_stability_sweep.cpp sweeps the grid of extreme
// eta / beta_R / sigma_a / eccentricity sets with the others at their defaults; this one varies all nine,
// eta' across 2 included), and with directions exactly along the fibre axis (u = +x). No NaN, no Inf, no
// negative value. tests/bench/extremes_sweep.cpp runs the same at 10^6 (README, "Reliability").
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "approx/convolution_table.h"
#include "approx/xu.h"
#include "extremes_sampler.h"

namespace hairshade {
namespace {

using test::finite_lobes;
using test::Geometry;
using test::non_negative;

constexpr int kSamples = 10000;

// The sweep's geometries with the exact axis cases first: wo and xi each +u, -u or a random direction.
std::vector<Geometry> geometries_with_axis(int n, unsigned seed) {
    std::vector<Geometry> out;
    const glm::dvec3 axis_cases[] = {{1, 0, 0}, {-1, 0, 0}, glm::normalize(glm::dvec3(0.3, 0.8, -0.5))};
    for (const glm::dvec3& wo : axis_cases)
        for (const glm::dvec3& xi : axis_cases)
            for (double lambda : {0.01, 0.5, 2.0}) out.push_back({wo, xi, lambda});
    for (const Geometry& g : test::sweep_geometries(n - int(out.size()), seed)) out.push_back(g);
    return out;
}

struct Tally {
    int count = 0, non_finite = 0, negative = 0;
    void add(const Lobes& l, const FiberParams& p, const Geometry& g, const char* what) {
        ++count;
        bool finite = finite_lobes(l), positive = non_negative(l);
        non_finite += !finite;
        negative += !positive;
        if ((!finite || !positive) && non_finite + negative <= 5)
            ADD_FAILURE() << what << (finite ? " negative" : " non-finite") << " at " << test::params_text(p) << " wo "
                          << test::vec_text(g.wo) << " wi/xi " << test::vec_text(g.xi) << " lambda " << g.lambda;
    }
};

TEST(ExtremesSweep, ExactSFiniteAndNonNegativeOverEveryParameterAndTheFibreAxis) {
    std::mt19937 rng(1801);
    Tally t;
    for (const Geometry& g : geometries_with_axis(kSamples, 1802)) {
        FiberParams p = test::random_extreme_params(rng);
        t.add(marschner_S(p, g.xi, g.wo), p, g, "S");
    }
    EXPECT_GE(t.count, kSamples);
    EXPECT_EQ(t.non_finite, 0);
    EXPECT_EQ(t.negative, 0);
}

TEST(ExtremesSweep, XuFiniteAndNonNegativeOverEveryParameterAndTheFibreAxis) {
    std::mt19937 rng(1803);
    Tally t;
    for (const Geometry& g : geometries_with_axis(kSamples, 1804)) {
        FiberParams p = test::random_extreme_params(rng);
        t.add(convolve_xu(p, g.wo, g.xi, g.lambda), p, g, "xu");
    }
    EXPECT_GE(t.count, kSamples);
    EXPECT_EQ(t.non_finite, 0);
    EXPECT_EQ(t.negative, 0);
}

// Eight random circular parameter sets, each two small tables (the shader's lookup code; built from each xu
// variant, as the renderer builds it for xu.variant, as in test_stability_sweep.cpp) looked up at 1250
// geometries.
TEST(ExtremesSweep, TableFiniteAndNonNegativeOverEveryParameterAndTheFibreAxis) {
    std::mt19937 rng(1805);
    constexpr int kSets = 8;
    Tally t;
    for (int k = 0; k < kSets; ++k) {
        FiberParams p = test::random_extreme_params(rng, true);
        for (ConvolutionTableSource source : {ConvolutionTableSource::XuSeed, ConvolutionTableSource::XuImproved}) {
            ConvolutionTable table = build_convolution_table(p, source, {16, 8, 8, 4}, 4, 2);
            for (const Geometry& g : geometries_with_axis(kSamples / kSets, 1806 + unsigned(k)))
                t.add(table.lookup(g.wo, g.xi, g.lambda), p, g, "table");
        }
    }
    EXPECT_GE(t.count, kSamples);
    EXPECT_EQ(t.non_finite, 0);
    EXPECT_EQ(t.negative, 0);
}

} // namespace
} // namespace hairshade
