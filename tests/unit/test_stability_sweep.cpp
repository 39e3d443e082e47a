// No NaN or Inf from xu or table anywhere in a 10^4-sample sweep that includes every extreme: theta at
// +-90 degrees, lambda 0.01 and 2, sigma_a 0 and 20, eta' across 2, eccentricity 0.85 / 1.15, beta_R 1 / 20
// degrees (scripts/reports/stability.md runs the same sweep at 10^6 through hairshade eval).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "extremes_sampler.h"
#include "stability_test_util.h"

namespace hairshade {
namespace {

using test::deg;
using test::finite_lobes;
using test::Geometry;
using test::non_negative;
using test::sweep_geometries;

struct SweepParams {
    FiberParams p;
    std::string name;
};

// eta 1.2 / 1.55 / 2.0 (eta' = 2 falls inside theta_d's range at 1.55 and 2.0) x beta_R x sigma_a x a.
std::vector<SweepParams> extreme_params(bool circular_only) {
    std::vector<SweepParams> out;
    for (double eta : {1.2, 1.55, 2.0})
        for (double beta : {1.0, 20.0})
            for (double sigma : {0.0, 20.0})
                for (double a : {0.85, 1.0, 1.15}) {
                    if (circular_only && a != 1.0) continue;
                    SweepParams s;
                    s.p.eta = eta;
                    s.p.beta_R_deg = beta;
                    s.p.sigma_a = {sigma, sigma, sigma};
                    s.p.eccentricity = a;
                    s.name = "eta " + std::to_string(eta) + " beta_R " + std::to_string(beta) + " sigma_a " +
                             std::to_string(sigma) + " a " + std::to_string(a);
                    out.push_back(s);
                }
    return out;
}

TEST(StabilitySweep, XuFiniteAndNonNegativeOverTenThousandSamplesWithEveryExtreme) {
    std::vector<SweepParams> params = extreme_params(false); // 36 sets
    const int per_set = 10000 / int(params.size()) + 1;
    int count = 0, bad = 0, negative = 0;
    for (size_t k = 0; k < params.size(); ++k)
        for (const Geometry& g : sweep_geometries(per_set, 100 + unsigned(k))) {
            Lobes l = convolve_xu(params[k].p, g.wo, g.xi, g.lambda);
            ++count;
            if (!finite_lobes(l)) {
                if (++bad <= 5) ADD_FAILURE() << "xu non-finite at " << params[k].name << " lambda " << g.lambda;
            }
            negative += !non_negative(l);
        }
    EXPECT_GE(count, 10000);
    EXPECT_EQ(bad, 0);
    EXPECT_EQ(negative, 0);
}

// The same sweep for xu's improved variant (glsl/hs_xu_improved.glsl, the renderer's default).
TEST(StabilitySweep, XuImprovedFiniteAndNonNegativeOverTenThousandSamplesWithEveryExtreme) {
    std::vector<SweepParams> params = extreme_params(false);
    const int per_set = 10000 / int(params.size()) + 1;
    int count = 0, bad = 0, negative = 0;
    for (size_t k = 0; k < params.size(); ++k)
        for (const Geometry& g : sweep_geometries(per_set, 100 + unsigned(k))) {
            Lobes l = convolve_xu_improved(params[k].p, g.wo, g.xi, g.lambda);
            ++count;
            if (!finite_lobes(l)) {
                if (++bad <= 5)
                    ADD_FAILURE() << "xu improved non-finite at " << params[k].name << " lambda " << g.lambda;
            }
            negative += !non_negative(l);
        }
    EXPECT_GE(count, 10000);
    EXPECT_EQ(bad, 0);
    EXPECT_EQ(negative, 0);
}

// The table at the shader's size for the default parameters (built from the default, improved, variant), and
// small tables (same lookup code, each xu variant as the source) for the 12 circular extreme parameter sets,
// which the shader-size build (seconds each) would make too slow for the suite.
TEST(StabilitySweep, TableFiniteAndNonNegativeOverTenThousandSamplesWithEveryExtreme) {
    std::vector<SweepParams> sets = extreme_params(true), params; // 12 sets
    std::vector<ConvolutionTable> tables;
    for (const SweepParams& s : sets)
        for (ConvolutionTableSource source : {ConvolutionTableSource::XuSeed, ConvolutionTableSource::XuImproved}) {
            params.push_back(s);
            tables.push_back(build_convolution_table(s.p, source, {16, 8, 8, 4}, 4, 2));
        }
    params.push_back({FiberParams{}, "defaults, shader-size table"});
    tables.push_back(build_convolution_table(FiberParams{}, ConvolutionTableSource::XuImproved));
    const int per_set = 10000 / int(params.size()) + 1;
    int count = 0, bad = 0, negative = 0;
    for (size_t k = 0; k < params.size(); ++k)
        for (const Geometry& g : sweep_geometries(per_set, 200 + unsigned(k))) {
            Lobes l = tables[k].lookup(g.wo, g.xi, g.lambda);
            ++count;
            if (!finite_lobes(l)) {
                if (++bad <= 5) ADD_FAILURE() << "table non-finite at " << params[k].name << " lambda " << g.lambda;
            }
            negative += !non_negative(l);
        }
    EXPECT_GE(count, 10000);
    EXPECT_EQ(bad, 0);
    EXPECT_EQ(negative, 0);
}

} // namespace
} // namespace hairshade
