// Measures Ren et al. 2010's convolution table (engine/approx/convolution_table.h) against its source and
// the reference at random points, by resolution: error, memory and build time (to choose the shader's
// HS_CT_* sizes; scripts/reports/convolution_table.md). Also checks the seed's unsigned cos theta axes.
// Usage: hairshade_conv_table_study [points [threads [improved|seed [source-only]]]]: the tables' source xu
// variant; source-only skips the reference (the sign check and the "vs reference" column) and measures the
// sizes of scripts/reports/convolution_table.md's improved-variant study against the source alone.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "approx/convolution_table.h"
#include "approx/xu.h"
#include "constants.h"
#include "reference/convolution.h"

using namespace hairshade;

namespace {

struct Point {
    glm::dvec3 wo, xi;
    double lambda;
    Lobes reference, xu;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Relative L1 of the lobes' sum over the points and channels: sum |a - b| / sum |b|.
template <class F>
double relative_l1(const std::vector<Point>& pts, F value, bool against_xu) {
    double num = 0.0, den = 0.0;
    for (const Point& p : pts) {
        glm::dvec3 a = value(p).total(), b = (against_xu ? p.xu : p.reference).total();
        for (int c = 0; c < 3; ++c) num += std::abs(a[c] - b[c]), den += std::abs(b[c]);
    }
    return den > 0.0 ? num / den : 0.0;
}

} // namespace

int main(int argc, char** argv) {
    int points = argc > 1 ? std::atoi(argv[1]) : 300;
    int threads = argc > 2 ? std::atoi(argv[2]) : 2;
    // the xu variant the tables are built from (the renderer builds them from xu.variant's; default improved)
    const bool improved = argc > 3 ? std::string(argv[3]) != "seed" : true;
    const ConvolutionTableSource source =
        improved ? ConvolutionTableSource::XuImproved : ConvolutionTableSource::XuSeed;
    const bool source_only = argc > 4 && std::string(argv[4]) == "source-only";
    FiberParams params;
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double theta_max = 85.0 * kPi / 180.0;
    auto dir = [](double theta, double phi) {
        return glm::dvec3(std::sin(theta), std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi));
    };

    // 1. The seed's cos theta axes: I at (theta_xi, theta_o) against (-theta_xi, -theta_o), same dphi, lambda
    if (!source_only) {
        double worst = 0.0, sum_diff = 0.0, sum = 0.0;
        for (int n = 0; n < 40; ++n) {
            double txi = (2.0 * u(rng) - 1.0) * theta_max, to = (2.0 * u(rng) - 1.0) * theta_max;
            double phi = u(rng) * kPi, lambda = 0.1 + 0.5 * u(rng);
            glm::dvec3 a = convolve_reference(params, dir(to, 0.0), dir(txi, phi), lambda).lobes.total();
            glm::dvec3 b = convolve_reference(params, dir(-to, 0.0), dir(-txi, phi), lambda).lobes.total();
            for (int c = 0; c < 3; ++c) {
                sum_diff += std::abs(a[c] - b[c]), sum += 0.5 * (a[c] + b[c]);
                worst = std::max(worst, std::abs(a[c] - b[c]) / std::max(1e-12, 0.5 * (a[c] + b[c])));
            }
        }
        std::printf("sign check (reference, 40 random points, lambda 0.1 .. 0.6): |I(txi, to) - I(-txi, -to)| "
                    "relative L1 %.3f, worst %.3f\n",
                    sum_diff / sum, worst);
    }

    // 2. random points: theta uniform in +-85 degrees, dphi in [0, pi], lambda log-uniform in [0.05, 4]
    std::vector<Point> pts(size_t(std::max(1, points)));
    auto t0 = std::chrono::steady_clock::now();
    for (Point& p : pts) {
        double txi = (2.0 * u(rng) - 1.0) * theta_max, to = (2.0 * u(rng) - 1.0) * theta_max;
        p.wo = dir(to, 0.0);
        p.xi = dir(txi, u(rng) * kPi);
        p.lambda = 0.05 * std::exp(u(rng) * std::log(4.0 / 0.05));
        if (!source_only) p.reference = convolve_reference(params, p.wo, p.xi, p.lambda).lobes;
    }
    double ref_s = seconds_since(t0) / double(pts.size());
    t0 = std::chrono::steady_clock::now();
    for (Point& p : pts)
        p.xu =
            improved ? convolve_xu_improved(params, p.wo, p.xi, p.lambda) : convolve_xu(params, p.wo, p.xi, p.lambda);
    double xu_s = seconds_since(t0) / double(pts.size());
    if (source_only)
        std::printf("%zu points: reference not run, xu (%s) %.1f us a point (one thread)\n", pts.size(),
                    improved ? "improved" : "seed, m = 4", 1e6 * xu_s);
    else
        std::printf("%zu points: reference %.2f ms a point, xu (%s) %.1f us a point (one thread)\n", pts.size(),
                    1e3 * ref_s, improved ? "improved" : "seed, m = 4", 1e6 * xu_s);
    if (!source_only)
        std::printf("xu against the reference: relative L1 %.4f\n",
                    relative_l1(
                        pts, [](const Point& p) { return p.xu; }, false));

    // 3. tables built from xu at several resolutions
    struct Config {
        ConvolutionTableSize size;
    };
    std::vector<ConvolutionTableSize> sizes = {
        {32, 16, 16, 6},  {48, 16, 24, 8},  {64, 24, 32, 10}, {64, 32, 32, 10},
        {96, 24, 32, 10}, {64, 24, 48, 10}, {64, 24, 32, 14}, {96, 32, 48, 14},
    };
    if (source_only) // the improved-variant study (issue 12's fifth pass)
        sizes = {{64, 24, 32, 10}, {64, 32, 32, 10}, {64, 32, 32, 14}, {96, 32, 32, 14}, {64, 32, 48, 14},
                 {64, 48, 32, 14}, {64, 48, 24, 14}, {64, 48, 16, 14}, {64, 48, 8, 14},  {64, 64, 16, 16},
                 {96, 40, 20, 14}, {80, 48, 20, 14}, {96, 48, 24, 14}, {96, 48, 16, 14}, {128, 64, 64, 20}};
    std::printf("\n%-18s %10s %10s %12s %12s %12s\n", "h x d x phi x nodes", "MiB(RGB16F)", "build s", "vs its source",
                "vs reference", "vs ref (ref src est.)");
    for (const ConvolutionTableSize& s : sizes) {
        t0 = std::chrono::steady_clock::now();
        ConvolutionTable t = build_convolution_table(params, source, s, 4, threads);
        double build = seconds_since(t0);
        auto look = [&](const Point& p) { return t.lookup(p.wo, p.xi, p.lambda); };
        double vs_src = relative_l1(pts, look, true);
        double vs_ref = source_only ? std::nan("") : relative_l1(pts, look, false); // nan: not measured
        double mib = double(s.texels()) * 8.0 / (1024.0 * 1024.0);                  // RGBA16F texels
        std::printf("%3d x %2d x %2d x %2d %10.1f %10.2f %12.4f %12.4f %12.1f h\n", s.h, s.d, s.phi, s.nodes, mib,
                    build, vs_src, vs_ref, source_only ? std::nan("") : double(s.texels()) / 3.0 * ref_s / 3600.0);
    }
    return 0;
}
