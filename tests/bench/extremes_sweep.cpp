// hairshade_extremes_sweep: issue 18's extremes sweep at full size: S, xu and table over N random samples
// (default 10^6) and the reference over M (default 10^4; ~80 ms each at ordinary parameters, up to its budget
// of 2 x 10^6 evaluations, ~3 s, near the fibre axis), every parameter over its valid
// range and edges and directions along the fibre axis (tests/unit/extremes_sampler.h, as the 10^4 suite
// test). Prints, per method, the samples, NaN/Inf and negative counts and the time; exits 1 on any bad value.
// Usage: hairshade_extremes_sweep [N [M [threads [first [methods]]]]]: `first` (a multiple of 1000) starts the
// reference at that sample, so that the 10^4 reference samples can be run in parts (each chunk of 1000 has its own
// seed: parts [0, 3000) and [3000, 10000) are the samples of one run over [0, 10000)). N = 0 skips S, xu and
// table. `methods`: a comma list of the N-sample sweeps to run, of S, xu, table (built from the seed variant) and
// table-improved (from the improved one, the renderer's default); all four by default.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "approx/convolution_table.h"
#include "approx/xu.h"
#include "extremes_sampler.h"
#include "reference/convolution.h"

using namespace hairshade;

namespace {

struct Result {
    long count = 0, non_finite = 0, negative = 0;
    double seconds = 0.0;
};

// Runs sample(i, rng) for i in [first, n) on `threads` workers, each chunk of 1000 with its own seeded rng.
Result sweep(const char* name, long n, int threads,
             const std::function<Lobes(long, std::mt19937&, FiberParams&, test::Geometry&)>& sample, long first = 0) {
    Result r;
    std::atomic<long> next{first};
    std::mutex m;
    auto start = std::chrono::steady_clock::now();
    auto worker = [&] {
        Result local;
        for (long chunk = next.fetch_add(1000); chunk < n; chunk = next.fetch_add(1000)) {
            std::mt19937 rng(unsigned(chunk) * 2654435761u + 18u);
            for (long i = chunk; i < std::min(n, chunk + 1000); ++i) {
                FiberParams p;
                test::Geometry g;
                Lobes l = sample(i, rng, p, g);
                ++local.count;
                bool finite = test::finite_lobes(l), positive = test::non_negative(l);
                local.non_finite += !finite;
                local.negative += !positive;
                if (!finite || !positive) {
                    std::lock_guard<std::mutex> lock(m);
                    if (r.non_finite + r.negative + local.non_finite + local.negative <= 5)
                        std::printf("  %s %s at %s wo %s wi/xi %s lambda %.17g\n", name,
                                    finite ? "negative" : "non-finite", test::params_text(p).c_str(),
                                    test::vec_text(g.wo).c_str(), test::vec_text(g.xi).c_str(), g.lambda);
                }
            }
        }
        std::lock_guard<std::mutex> lock(m);
        r.count += local.count, r.non_finite += local.non_finite, r.negative += local.negative;
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-14s %10ld %11ld %9ld %10.1f\n", name, r.count, r.non_finite, r.negative, r.seconds);
    std::fflush(stdout);
    return r;
}

// One geometry of the sweep: a tenth exactly along the axis (+-u for wo and/or xi), the rest from
// sweep_geometries' distribution (its extremes and random directions).
test::Geometry geometry(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    test::Geometry g = test::sweep_geometries(65, unsigned(rng()))[64 + 0];
    if (u(rng) < 0.1) {
        const glm::dvec3 axis(u(rng) < 0.5 ? 1.0 : -1.0, 0.0, 0.0);
        double r = u(rng);
        if (r < 0.4)
            g.wo = axis;
        else if (r < 0.8)
            g.xi = axis;
        else
            g.wo = axis, g.xi = u(rng) < 0.5 ? axis : -axis;
    }
    return g;
}

} // namespace

int main(int argc, char** argv) {
    const long n = argc > 1 ? std::atol(argv[1]) : 1000000;
    const long m = argc > 2 ? std::atol(argv[2]) : 10000;
    const int threads = argc > 3 ? std::atoi(argv[3]) : int(std::max(1u, std::thread::hardware_concurrency()));
    const long first = argc > 4 ? std::atol(argv[4]) : 0;
    const std::string methods = "," + std::string(argc > 5 ? argv[5] : "S,xu,table,table-improved") + ",";
    auto runs = [&](const char* method) { return methods.find("," + std::string(method) + ",") != std::string::npos; };
    if (first < 0 || first % 1000 != 0 || (m > 0 && first >= m)) {
        std::fprintf(stderr, "hairshade_extremes_sweep: first must be a multiple of 1000 below M\n");
        return 2;
    }
    std::printf("# extremes sweep: %ld samples of S, xu and table, the reference's samples [%ld, %ld), %d threads\n", n,
                first, m, threads);
    std::printf("%-14s %10s %11s %9s %10s\n", "method", "samples", "NaN or Inf", "negative", "seconds");
    long bad = 0;
    auto add = [&](const Result& r) { bad += r.non_finite + r.negative; };
    if (n > 0) {
        if (runs("S"))
            add(sweep("S", n, threads, [](long, std::mt19937& rng, FiberParams& p, test::Geometry& g) {
                p = test::random_extreme_params(rng);
                g = geometry(rng);
                return marschner_S(p, g.xi, g.wo);
            }));
        if (runs("xu"))
            add(sweep("xu", n, threads, [](long, std::mt19937& rng, FiberParams& p, test::Geometry& g) {
                p = test::random_extreme_params(rng);
                g = geometry(rng);
                return convolve_xu(p, g.wo, g.xi, g.lambda);
            }));
        // 40 random circular sets as small tables (the shader's lookup code, each xu variant as the source), n / 40
        // lookups each
        for (ConvolutionTableSource source : {ConvolutionTableSource::XuSeed, ConvolutionTableSource::XuImproved}) {
            const char* name = source == ConvolutionTableSource::XuSeed ? "table" : "table-improved";
            if (!runs(name)) continue;
            constexpr int kTables = 40;
            std::vector<ConvolutionTable> tables;
            std::vector<FiberParams> table_params;
            std::mt19937 table_rng(1807);
            for (int k = 0; k < kTables; ++k) {
                table_params.push_back(test::random_extreme_params(table_rng, true));
                tables.push_back(build_convolution_table(table_params.back(), source, {16, 8, 8, 4}, 4, threads));
            }
            add(sweep(name, n, threads, [&](long i, std::mt19937& rng, FiberParams& p, test::Geometry& g) {
                const int k = int(i % kTables);
                p = table_params[size_t(k)];
                g = geometry(rng);
                return tables[size_t(k)].lookup(g.wo, g.xi, g.lambda);
            }));
        }
    }
    if (m > 0) {
        // the quadrature stops unconverged at its budget of evaluations (ReferenceSettings): counted, not a failure
        std::atomic<long> unconverged{0}, evaluations{0};
        add(sweep(
            "reference", m, threads,
            [&](long, std::mt19937& rng, FiberParams& p, test::Geometry& g) {
                p = test::random_extreme_params(rng);
                g = geometry(rng);
                ReferenceResult r = convolve_reference(p, g.wo, g.xi, g.lambda);
                unconverged += !r.converged;
                evaluations += r.evaluations;
                return r.lobes;
            },
            first));
        std::printf("reference: %ld of %ld unconverged (subdivision limit or budget of evaluations), %.3g evaluations "
                    "of S a sample\n",
                    unconverged.load(), m - first, double(evaluations.load()) / double(m - first));
    }
    std::printf("%s\n",
                bad ? "FAILED: NaN, Inf or negative values (inputs above)" : "clean: no NaN, Inf or negative value");
    return bad ? 1 : 0;
}
