// Ren et al. 2010's convolution table (engine/approx/convolution_table.h): its source at the nodes, its
// source between them within the bound measured by tests/bench/conv_table_study.cpp, and the reason for
// its signed axes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "approx/convolution_table.h"
#include "approx/xu.h"
#include "constants.h"
#include "glsl_mirror.h"
#include "input_error_of.h"
#include "reference/convolution.h"
#include "render/render_settings.h"

namespace hairshade {
namespace {

glm::dvec3 direction(double theta, double phi) {
    return {std::sin(theta), std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi)};
}

// Sum over points and channels of |a - b| over sum of |b|, lobes summed.
struct RelativeL1 {
    double num = 0.0, den = 0.0;
    void add(const Lobes& a, const Lobes& b) {
        for (int c = 0; c < 3; ++c) num += std::abs(a.total()[c] - b.total()[c]), den += std::abs(b.total()[c]);
    }
    double value() const { return den > 0.0 ? num / den : 0.0; }
};

// The shader-size table built from variant v's closed form (the renderer builds it from xu.variant's).
const ConvolutionTable& shader_table(XuVariant v = XuVariant::Improved) {
    static const ConvolutionTable seed = build_convolution_table(FiberParams{}, ConvolutionTableSource::XuSeed);
    static const ConvolutionTable improved = build_convolution_table(FiberParams{}, ConvolutionTableSource::XuImproved);
    return v == XuVariant::Improved ? improved : seed;
}

// The table's source: variant v's closed form (the seed's at the table's m).
Lobes source(XuVariant v, const FiberParams& p, const glm::dvec3& wo, const glm::dvec3& xi, double lambda) {
    return v == XuVariant::Improved ? convolve_xu_improved(p, wo, xi, lambda)
                                    : convolve_xu(p, wo, xi, lambda, kConvolutionTableIntervals);
}

const XuVariant kVariants[] = {XuVariant::Seed, XuVariant::Improved};

// At a node (its directions and bandwidth) the lookup is the source there, to float rounding: the
// layout, the coordinates and the node bandwidths agree between builder and lookup.
TEST(ConvolutionTable, ReproducesItsSourceAtTheNodes) {
    for (XuVariant v : kVariants) {
        SCOPED_TRACE(xu_variant_name(v));
        const ConvolutionTable& t = shader_table(v);
        FiberParams p;
        glm::ivec4 sizes(t.size.h, t.size.d, t.size.phi, t.size.nodes);
        int checked = 0;
        for (int node : {0, 3, t.size.nodes - 1})
            for (int i : {5, t.size.h / 2, t.size.h - 9})
                for (int j : {3, t.size.d / 2 + 1})
                    for (int k : {0, 7, t.size.phi - 1}) {
                        glm::dvec3 angles(sl::hs_ct_node_angles(i, j, k, sizes));
                        if (std::abs(angles.x) >= 0.5 * kPi - 1e-3 || std::abs(angles.y) >= 0.5 * kPi - 1e-3) continue;
                        glm::dvec3 wo, xi;
                        convolution_table_node_directions(angles, wo, xi);
                        double lambda = sl::hs_ct_lambda_node(node, t.size.nodes);
                        Lobes want = source(v, p, wo, xi, lambda);
                        Lobes got = t.lookup(wo, xi, lambda);
                        for (int lobe = 0; lobe < 3; ++lobe)
                            for (int c = 0; c < 3; ++c) {
                                double w = want.lobe(lobe)[c], g = got.lobe(lobe)[c];
                                EXPECT_NEAR(g, w, 2e-3 * std::abs(w) + 1e-7 * std::abs(want.total()[c]) + 1e-9)
                                    << lobe_name(lobe) << " node " << node << " texel " << i << " " << j << " " << k;
                            }
                        ++checked;
                    }
        EXPECT_GT(checked, 30);
    }
}

// Between the nodes (random directions and bandwidths) the table stays within the bound that
// tests/bench/conv_table_study.cpp measured for the shader's sizes (scripts/reports/convolution_table.md):
// 0.0115 from the improved variant over its 3,000 points; over these 400, 0.0088 from the improved variant
// and 0.0095 from the seed's (0.034 at the sizes before, 64 x 24 x 32 x 10, whose bound was 0.05).
TEST(ConvolutionTable, ReproducesItsSourceBetweenNodesWithinTheMeasuredBound) {
    for (XuVariant v : kVariants) {
        const ConvolutionTable& t = shader_table(v);
        FiberParams p;
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const double theta_max = 85.0 * kPi / 180.0;
        RelativeL1 err;
        for (int n = 0; n < 400; ++n) {
            glm::dvec3 wo = direction((2.0 * u(rng) - 1.0) * theta_max, 0.0);
            glm::dvec3 xi = direction((2.0 * u(rng) - 1.0) * theta_max, u(rng) * kPi);
            double lambda = 0.05 * std::exp(u(rng) * std::log(4.0 / 0.05));
            err.add(t.lookup(wo, xi, lambda), source(v, p, wo, xi, lambda));
        }
        std::printf("[ table    ] relative L1 against its source (%s) between the nodes: %.4f\n", xu_variant_name(v),
                    err.value());
        EXPECT_LT(err.value(), 0.02) << xu_variant_name(v);
    }
}

// The seed's axes cos theta_xi, cos theta_o cannot tell (theta_xi, theta_o) from (-theta_xi, -theta_o),
// but I differs there (M_p's shift alpha_p): the table's signed axes keep the difference.
TEST(ConvolutionTable, SignedAnglesAreNeededAndKept) {
    const ConvolutionTable& t = shader_table();
    FiberParams p;
    double ti = 0.35, to = 0.25, phi = 0.6, lambda = 0.3;
    ReferenceSettings loose;
    loose.rel_tol = 1e-4;
    glm::dvec3 a = convolve_reference(p, direction(to, 0.0), direction(ti, phi), lambda, loose).lobes.total();
    glm::dvec3 b = convolve_reference(p, direction(-to, 0.0), direction(-ti, phi), lambda, loose).lobes.total();
    EXPECT_GT(std::abs(a.g - b.g), 0.2 * b.g) << "the exact I at opposite signs";
    // the table keeps the difference, the same way round, near its source xu (a single point: the table's
    // interpolation error at one point is larger than its mean over random points, 1%)
    glm::dvec3 ta = t.lookup(direction(to, 0.0), direction(ti, phi), lambda).total();
    glm::dvec3 tb = t.lookup(direction(-to, 0.0), direction(-ti, phi), lambda).total();
    glm::dvec3 xa = convolve_xu(p, direction(to, 0.0), direction(ti, phi), lambda, kConvolutionTableIntervals).total();
    glm::dvec3 xb =
        convolve_xu(p, direction(-to, 0.0), direction(-ti, phi), lambda, kConvolutionTableIntervals).total();
    EXPECT_NEAR(ta.g, xa.g, 0.2 * xa.g);
    EXPECT_NEAR(tb.g, xb.g, 0.2 * xb.g);
    EXPECT_GT((ta.g - tb.g) * (a.g - b.g), 0.0);
    EXPECT_GT(std::abs(ta.g - tb.g), 0.2 * std::min(ta.g, tb.g));
}

// The table is for circular fibres: the build ignores the eccentricity (the renderer shades eccentric
// fibres by xu instead).
TEST(ConvolutionTable, BuildsForCircularFibres) {
    ConvolutionTableSize small{8, 4, 4, 2};
    FiberParams round, eccentric;
    eccentric.eccentricity = 0.85;
    ConvolutionTable a = build_convolution_table(round, ConvolutionTableSource::XuSeed, small, 4, 1);
    ConvolutionTable b = build_convolution_table(eccentric, ConvolutionTableSource::XuSeed, small, 4, 2);
    EXPECT_EQ(a.texels, b.texels);
    EXPECT_EQ(a.texels.size(), small.texels() * 3);
    EXPECT_NE(test::input_error_of([&] {
                  build_convolution_table(round, ConvolutionTableSource::XuSeed, {8, 1, 4, 2});
              }).find("at least 2"),
              std::string::npos);
}

} // namespace
} // namespace hairshade
