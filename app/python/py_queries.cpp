// eval's point queries over numpy arrays: S(wi, wo) and the convolution I(wo; xi, lambda) by xu, table or reference.
#include "py_queries.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

#include "approx/convolution_table.h"
#include "approx/xu.h"
#include "input_error.h"
#include "py_convert.h"
#include "reference/convolution.h"
#include "scattering/marschner.h"
#include "scene/params_json.h"

namespace hairshade::python {

namespace {

FiberParams params_of(const py::object& params) {
    if (params.is_none()) return FiberParams{};
    if (!py::isinstance<py::dict>(params))
        throw InputError("params: expected a dict {name: value} (`hairshade params`)");
    return params_from_json(to_json(params, "params"));
}

// (N, 3) or (3,) directions (one row), normalised: scaled by the largest component first, as eval does.
// InputError naming the row for a zero or non-finite vector.
std::vector<glm::dvec3> directions(const py::handle& value, const char* what) {
    py::array_t<double> a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!a) throw InputError(std::string(what) + ": expected an (N, 3) or (3,) array");
    a = float64_rows(a.ndim() == 1 ? a.attr("reshape")(1, -1) : py::object(a), 3, what);
    std::vector<glm::dvec3> out(size_t(a.shape(0)));
    for (size_t i = 0; i < out.size(); ++i) {
        glm::dvec3 v(a.at(py::ssize_t(i), 0), a.at(py::ssize_t(i), 1), a.at(py::ssize_t(i), 2));
        const std::string at = std::string(what) + "[" + std::to_string(i) + "]";
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
            throw InputError(at + ": not a finite vector");
        const double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
        if (largest == 0.0) throw InputError(at + ": zero vector has no direction");
        out[i] = glm::normalize(v / largest);
    }
    return out;
}

// Broadcasts one row to `n` rows, or checks that the rows are `n`.
template <class T>
void match_rows(std::vector<T>& rows, size_t n, const char* what) {
    if (rows.size() == 1 && n > 1) rows.assign(n, rows[0]);
    if (rows.size() != n)
        throw InputError(std::string(what) + ": " + std::to_string(rows.size()) + " rows where the others have " +
                         std::to_string(n));
}

// f(i) for i in [0, n) on `threads` threads, with the GIL released; the first exception is rethrown.
template <class F>
void parallel_for(size_t n, int threads, F f) {
    py::gil_scoped_release nogil;
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto worker = [&] {
        for (size_t i = next++; i < n; i = next++) {
            try {
                f(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(failure_mutex);
                if (!failure) failure = std::current_exception();
                next = n;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

int thread_count(int threads) {
    if (threads < 0 || threads > 256) throw InputError("threads must be 0 (every core) .. 256");
    return threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
}

py::dict lobes_arrays(const std::vector<Lobes>& lobes) {
    const auto n = py::ssize_t(lobes.size());
    py::dict d;
    for (int p = 0; p < 4; ++p) {
        py::array_t<double> a({n, py::ssize_t(3)});
        for (py::ssize_t i = 0; i < n; ++i) {
            const Lobes& l = lobes[size_t(i)];
            const glm::dvec3 v = p < 3 ? l.lobe(p) : l.total();
            for (int c = 0; c < 3; ++c) a.mutable_at(i, c) = v[c];
        }
        d[p == 0 ? "R" : p == 1 ? "TT" : p == 2 ? "TRT" : "total"] = a;
    }
    return d;
}

py::dict S(const py::object& wi, const py::object& wo, const py::object& params, int threads) {
    const FiberParams p = params_of(params);
    std::vector<glm::dvec3> in = directions(wi, "wi"), out = directions(wo, "wo");
    const size_t n = std::max(in.size(), out.size());
    match_rows(in, n, "wi"), match_rows(out, n, "wo");
    std::vector<Lobes> lobes(n);
    parallel_for(n, thread_count(threads), [&](size_t i) { lobes[i] = marschner_S(p, in[i], out[i]); });
    return lobes_arrays(lobes);
}

py::dict convolve(const py::object& wo, const py::object& xi, const py::object& lambda, const std::string& method,
                  const py::object& params, int m, const py::object& variant_arg, double tolerance, int threads) {
    const FiberParams p = params_of(params);
    if (method != "xu" && method != "reference" && method != "table")
        throw InputError("method: unknown method '" + method + "' (expected \"xu\", \"reference\" or \"table\")");
    // xu: its closed form (default seed); table: the closed form it is built from (default improved, as the
    // renderer's default xu.variant builds it)
    if (!variant_arg.is_none() && !py::isinstance<py::str>(variant_arg))
        throw InputError("variant: expected \"seed\" or \"improved\"");
    const std::string variant =
        variant_arg.is_none() ? (method == "table" ? "improved" : "seed") : variant_arg.cast<std::string>();
    if (variant != "seed" && variant != "improved") throw InputError("variant: expected \"seed\" or \"improved\"");
    if (!variant_arg.is_none() && method == "reference")
        throw InputError("variant: only with method \"xu\" or \"table\"");
    if (m < 2 || m > kMaxQuadratureIntervals)
        throw InputError("m = " + std::to_string(m) + " is outside [2, " + std::to_string(kMaxQuadratureIntervals) +
                         "]");
    if (!(tolerance >= 1e-9 && tolerance <= 1e-2)) throw InputError("tolerance is outside [1e-09, 0.01]");
    std::vector<glm::dvec3> out = directions(wo, "wo"), centre = directions(xi, "xi");
    py::array_t<double> lam_array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(lambda);
    if (!lam_array || lam_array.ndim() > 1) throw InputError("lambda: expected a number or an (N,) array");
    std::vector<double> lam(lam_array.data(), lam_array.data() + lam_array.size());
    for (size_t i = 0; i < lam.size(); ++i)
        if (!(lam[i] >= 0.01 && lam[i] <= 8.0))
            throw InputError("lambda[" + std::to_string(i) + "] = " + std::to_string(lam[i]) + " is outside [0.01, 8]");
    const size_t n = std::max({out.size(), centre.size(), lam.size()});
    match_rows(out, n, "wo"), match_rows(centre, n, "xi"), match_rows(lam, n, "lambda");
    const int workers = thread_count(threads);
    ConvolutionTable table;
    if (method == "table") {
        if (p.eccentricity != 1.0)
            throw InputError("method \"table\" is for circular fibres (eccentricity 1, got " +
                             std::to_string(p.eccentricity) + "): use \"xu\" for eccentric fibres");
        py::gil_scoped_release nogil;
        table =
            build_convolution_table(p, table_source_of(variant == "improved" ? XuVariant::Improved : XuVariant::Seed),
                                    shader_convolution_table_size(), kConvolutionTableIntervals, workers);
    }
    std::vector<Lobes> lobes(n);
    std::vector<char> converged(n, 1);
    ReferenceSettings rs;
    rs.rel_tol = tolerance;
    parallel_for(n, workers, [&](size_t i) {
        if (method == "table") {
            lobes[i] = table.lookup(out[i], centre[i], lam[i]);
        } else if (method == "reference") {
            ReferenceResult r = convolve_reference(p, out[i], centre[i], lam[i], rs);
            lobes[i] = r.lobes, converged[i] = r.converged;
        } else if (variant == "improved") {
            lobes[i] = convolve_xu_improved(p, out[i], centre[i], lam[i]);
        } else {
            lobes[i] = convolve_xu(p, out[i], centre[i], lam[i], m);
        }
    });
    py::dict d = lobes_arrays(lobes);
    if (method == "reference") {
        py::array_t<bool> ok({py::ssize_t(n)});
        for (size_t i = 0; i < n; ++i) ok.mutable_at(py::ssize_t(i)) = converged[i] != 0;
        d["converged"] = ok;
    }
    return d;
}

} // namespace

void bind_queries(py::module_& m) {
    m.def("S", &S, py::arg("wi"), py::arg("wo"), py::arg("params") = py::none(), py::arg("threads") = 0,
          "The exact fibre scattering S(wi, wo) (eval's op \"S\") over (N, 3) or (3,) directions (normalised; one "
          "row is repeated): {\"R\", \"TT\", \"TRT\", \"total\"}, each float64 (N, 3). params: {name: value} as a "
          "scene's params. threads 0: every core. The GIL is released while it computes.");
    m.def("convolve", &convolve, py::arg("wo"), py::arg("xi"), py::arg("lam"), py::arg("method") = "xu",
          py::arg("params") = py::none(), py::arg("m") = kDefaultQuadratureIntervals, py::arg("variant") = py::none(),
          py::arg("tolerance") = ReferenceSettings{}.rel_tol, py::arg("threads") = 0,
          "The convolution I(wo; xi, lambda) of S with an SRBF light (eval's op \"convolve\") over arrays of wo, xi "
          "(N, 3) and lam (N,) (one row or a number is repeated): method \"xu\" (m intervals; variant \"seed\", the "
          "default, or \"improved\"), \"table\" (variant: the closed form it is built from, default \"improved\") or "
          "\"reference\" (tolerance; adds \"converged\", bool (N,)). Returns {\"R\", "
          "\"TT\", \"TRT\", \"total\"}, float64 (N, 3).");
}

} // namespace hairshade::python
