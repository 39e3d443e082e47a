// Speed of the exact model, of Xu's and the reference's convolution per (pixel, light), and of the tables.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "approx/xu.h"
#include "approx/xu_fit_tables.h"
#include "approx/xu_tables.h"
#include "reference/convolution.h"
#include "scattering/marschner.h"

namespace {

using namespace hairshade;

// Random (viewer, light) pairs over the sphere, fixed seed.
struct Geometry {
    glm::dvec3 wo, xi;
};

std::vector<Geometry> geometries(int n) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> t(-1.3, 1.3), p(-3.14159, 3.14159);
    std::vector<Geometry> g;
    for (int i = 0; i < n; ++i) g.push_back({fiber_direction(t(rng), p(rng)), fiber_direction(t(rng), p(rng))});
    return g;
}

void BM_ExactS(benchmark::State& state) {
    FiberParams params;
    std::vector<Geometry> g = geometries(1024);
    size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(marschner_S(params, g[i].xi, g[i].wo));
        i = (i + 1) % g.size();
    }
    state.SetItemsProcessed(int64_t(state.iterations()));
}
BENCHMARK(BM_ExactS);

// One (pixel, light) of Xu's approximation; the argument is m.
void BM_XuConvolution(benchmark::State& state) {
    FiberParams params;
    std::vector<Geometry> g = geometries(1024);
    xu_tables();
    size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(convolve_xu(params, g[i].wo, g[i].xi, 0.4, int(state.range(0))));
        i = (i + 1) % g.size();
    }
    state.SetItemsProcessed(int64_t(state.iterations()));
}
BENCHMARK(BM_XuConvolution)->Arg(2)->Arg(3)->Arg(4)->Arg(6)->Arg(8);

// The same (pixel, light) by xu's improved variant (glsl/hs_xu_improved.glsl), which has no m.
void BM_XuImprovedConvolution(benchmark::State& state) {
    FiberParams params;
    std::vector<Geometry> g = geometries(1024);
    xu_tables();
    for (const Geometry& x : g) convolve_xu_improved(params, x.wo, x.xi, 0.4); // the fit tables' nodes
    size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(convolve_xu_improved(params, g[i].wo, g[i].xi, 0.4));
        i = (i + 1) % g.size();
    }
    state.SetItemsProcessed(int64_t(state.iterations()));
}
BENCHMARK(BM_XuImprovedConvolution);

// The per-edit fit tables (both variants' nodes; what an edit of eta, sigma_a, w_c ... rebuilds).
void BM_XuFitTablesBuild(benchmark::State& state) {
    FiberParams params;
    for (auto _ : state) benchmark::DoNotOptimize(build_xu_fit_tables(params));
}
BENCHMARK(BM_XuFitTablesBuild)->Unit(benchmark::kMillisecond);

// One (pixel, light) of the brute-force reference at its default tolerance.
void BM_ReferenceConvolution(benchmark::State& state) {
    FiberParams params;
    std::vector<Geometry> g = geometries(64);
    size_t i = 0;
    long evaluations = 0;
    for (auto _ : state) {
        ReferenceResult r = convolve_reference(params, g[i].wo, g[i].xi, 0.4);
        evaluations += r.evaluations;
        benchmark::DoNotOptimize(r);
        i = (i + 1) % g.size();
    }
    state.SetItemsProcessed(int64_t(state.iterations()));
    state.counters["S_evals_per_convolution"] = double(evaluations) / double(state.iterations());
}
BENCHMARK(BM_ReferenceConvolution)->Unit(benchmark::kMillisecond)->Iterations(64);

void BM_TableBuild(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(build_xu_tables());
}
BENCHMARK(BM_TableBuild)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
