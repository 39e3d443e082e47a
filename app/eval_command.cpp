// `hairshade eval`: parses the JSON request of DESIGN §5, evaluates its queries in parallel, answers.
#include "eval_command.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "approx/convolution_table.h"
#include "approx/xu.h"
#include "input_error.h"
#include "reference/convolution.h"
#include "scattering/marschner.h"
#include "scene/params_json.h"

namespace hairshade {

namespace {

using nlohmann::json;

enum class Op { S, Convolve };
enum class Method { Xu, Reference, Table };

struct Query {
    Op op = Op::S;
    Method method = Method::Xu;
    glm::dvec3 wi{0.0}, wo{0.0}, xi{0.0};
    double lambda = 0.0;
    int m = kDefaultQuadratureIntervals;
    // "variant" with method xu (its closed form; default seed) or table (the closed form the table is built
    // from; default improved, as the renderer's default xu.variant builds it)
    XuVariant variant = XuVariant::Seed;
    double tolerance = ReferenceSettings{}.rel_tol;
};

glm::dvec3 unit_vector(const json& q, const std::string& key, const std::string& where) {
    if (!q.contains(key)) throw InputError(where + ": missing '" + key + "'");
    const json& v = q[key];
    if (!v.is_array() || v.size() != 3) throw InputError(where + "." + key + ": expected [x, y, z]");
    glm::dvec3 r(0.0);
    for (int i = 0; i < 3; ++i) {
        if (!v[size_t(i)].is_number()) throw InputError(where + "." + key + ": expected numbers");
        r[i] = v[size_t(i)].get<double>();
        if (!std::isfinite(r[i])) throw InputError(where + "." + key + ": not a finite number");
    }
    // scale by the largest component first, so that neither huge nor tiny vectors over- or underflow
    double largest = std::max({std::abs(r.x), std::abs(r.y), std::abs(r.z)});
    if (largest == 0.0) throw InputError(where + "." + key + ": zero vector has no direction");
    return glm::normalize(r / largest);
}

double number_in(const json& q, const std::string& key, const std::string& where, double lo, double hi) {
    if (!q.contains(key)) throw InputError(where + ": missing '" + key + "'");
    if (!q[key].is_number()) throw InputError(where + "." + key + ": expected a number");
    double v = q[key].get<double>();
    if (!(v >= lo && v <= hi)) {
        std::ostringstream msg;
        msg << where << "." << key << " = " << v << " is outside [" << lo << ", " << hi << "]";
        throw InputError(msg.str());
    }
    return v;
}

void check_keys(const json& obj, const std::string& where, std::initializer_list<const char*> allowed) {
    for (const auto& item : obj.items()) {
        bool known = false;
        for (const char* a : allowed) known = known || item.key() == a;
        if (!known) throw InputError(where + ": unknown key '" + item.key() + "'");
    }
}

Query parse_query(const json& q, const std::string& where) {
    if (!q.is_object()) throw InputError(where + ": expected an object");
    if (!q.contains("op") || !q["op"].is_string()) throw InputError(where + ": missing \"op\" (\"S\" or \"convolve\")");
    Query r;
    std::string op = q["op"];
    if (op == "S") {
        check_keys(q, where, {"op", "wi", "wo"});
        r.op = Op::S;
        r.wi = unit_vector(q, "wi", where);
        r.wo = unit_vector(q, "wo", where);
        return r;
    }
    if (op != "convolve") throw InputError(where + ".op: unknown op '" + op + "' (expected \"S\" or \"convolve\")");
    check_keys(q, where, {"op", "wo", "xi", "lambda", "method", "m", "tolerance", "variant"});
    r.op = Op::Convolve;
    r.wo = unit_vector(q, "wo", where);
    r.xi = unit_vector(q, "xi", where);
    r.lambda = number_in(q, "lambda", where, 0.01, 8.0);
    if (q.contains("method")) {
        if (!q["method"].is_string()) throw InputError(where + ".method: expected \"xu\", \"reference\" or \"table\"");
        std::string m = q["method"];
        if (m == "xu")
            r.method = Method::Xu;
        else if (m == "reference")
            r.method = Method::Reference;
        else if (m == "table")
            r.method = Method::Table;
        else
            throw InputError(where + ".method: unknown method '" + m +
                             "' (expected \"xu\", \"reference\" or \"table\")");
    }
    if (q.contains("m")) {
        if (!q["m"].is_number() || q["m"].get<double>() != std::floor(q["m"].get<double>()))
            throw InputError(where + ".m: expected an integer");
        r.m = int(number_in(q, "m", where, 2, kMaxQuadratureIntervals)); // m = 1 has no interior point: always 0
    }
    if (r.method == Method::Table) r.variant = XuVariant::Improved;
    if (q.contains("variant")) {
        if (r.method == Method::Reference)
            throw InputError(where + ".variant: only with \"method\": \"xu\" or \"table\"");
        if (!q["variant"].is_string() || (q["variant"] != "seed" && q["variant"] != "improved"))
            throw InputError(where + ".variant: expected \"seed\" or \"improved\"");
        r.variant = q["variant"] == "improved" ? XuVariant::Improved : XuVariant::Seed;
    }
    if (q.contains("tolerance")) r.tolerance = number_in(q, "tolerance", where, 1e-9, 1e-2);
    return r;
}

bool is_reference(const Query& q) { return q.op == Op::Convolve && q.method == Method::Reference; }

json rgb(const glm::dvec3& v) { return json::array({v.r, v.g, v.b}); }

json lobes_json(const Lobes& l) {
    return {{"R", rgb(l.R)}, {"TT", rgb(l.TT)}, {"TRT", rgb(l.TRT)}, {"total", rgb(l.total())}};
}

const char* method_text(Method m) { return m == Method::Xu ? "xu" : (m == Method::Table ? "table" : "reference"); }

// One query's answer; `converged` is false when the reference ran out of quadrature pieces. `tables` are
// the convolution tables of p (method table) by XuVariant, those the queries use built before they run.
Lobes evaluate(const FiberParams& p, const Query& q, const ConvolutionTable* tables, bool& converged) {
    converged = true;
    if (q.op == Op::S) return marschner_S(p, q.wi, q.wo);
    if (q.method == Method::Xu && q.variant == XuVariant::Improved)
        return convolve_xu_improved(p, q.wo, q.xi, q.lambda);
    if (q.method == Method::Xu) return convolve_xu(p, q.wo, q.xi, q.lambda, q.m);
    if (q.method == Method::Table) return tables[int(q.variant)].lookup(q.wo, q.xi, q.lambda);
    ReferenceSettings s;
    s.rel_tol = q.tolerance;
    ReferenceResult r = convolve_reference(p, q.wo, q.xi, q.lambda, s);
    converged = r.converged;
    return r.lobes;
}

std::string vec_text(const glm::dvec3& v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.2f,%.2f,%.2f)", v.x, v.y, v.z);
    return buf;
}

void print_table(std::ostream& out, const std::vector<Query>& queries, const std::vector<Lobes>& results) {
    auto luminance = [](const glm::dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
    out << "values are luminance (0.2126 R + 0.7152 G + 0.0722 B) of each lobe\n";
    out << std::left << std::setw(4) << "#" << std::setw(10) << "op" << std::setw(10) << "method" << std::setw(20)
        << "wo" << std::setw(20) << "wi / xi" << std::setw(8) << "lambda" << std::right;
    for (const char* h : {"R", "TT", "TRT", "total"}) out << std::setw(12) << h;
    out << "\n";
    for (size_t i = 0; i < queries.size(); ++i) {
        const Query& q = queries[i];
        bool s = q.op == Op::S;
        out << std::left << std::setw(4) << i << std::setw(10) << (s ? "S" : "convolve") << std::setw(10)
            << (s ? "exact" : method_text(q.method)) << std::setw(20) << vec_text(q.wo) << std::setw(20)
            << vec_text(s ? q.wi : q.xi) << std::setw(8);
        if (s)
            out << "-";
        else
            out << std::fixed << std::setprecision(3) << q.lambda;
        out << std::right << std::scientific << std::setprecision(4);
        const Lobes& l = results[i];
        for (const glm::dvec3& v : {l.R, l.TT, l.TRT, l.total()}) out << std::setw(12) << luminance(v);
        out << std::defaultfloat << "\n";
    }
}

} // namespace

void run_eval(std::istream& in, std::ostream& out, std::ostream& err, EvalFormat format, int threads) {
    json request;
    try {
        request = json::parse(in);
    } catch (const json::exception& e) { // parse errors, and numbers too large for a double
        throw InputError(std::string("stdin: malformed JSON: ") + e.what());
    }
    if (!request.is_object()) throw InputError("stdin: expected a JSON object {\"params\": ..., \"queries\": [...]}");
    check_keys(request, "request", {"params", "queries"});
    FiberParams params = request.contains("params") ? params_from_json(request["params"]) : FiberParams{};
    if (!request.contains("queries")) throw InputError("request: missing \"queries\" array");
    if (!request["queries"].is_array()) throw InputError("request.queries: expected an array");
    std::vector<Query> queries;
    for (size_t i = 0; i < request["queries"].size(); ++i)
        queries.push_back(parse_query(request["queries"][i], "queries[" + std::to_string(i) + "]"));

    int slow = 0, tabled[2] = {0, 0};
    for (const Query& q : queries) {
        slow += is_reference(q);
        if (q.op == Op::Convolve && q.method == Method::Table) ++tabled[int(q.variant)];
    }
    // method table: Ren et al. 2010's convolution table of these parameters, as the renderer builds it from
    // each variant the queries name
    ConvolutionTable tables[2];
    for (XuVariant v : {XuVariant::Seed, XuVariant::Improved}) {
        if (tabled[int(v)] == 0) continue;
        if (params.eccentricity != 1.0)
            throw InputError("method \"table\" is for circular fibres (eccentricity 1, got " +
                             std::to_string(params.eccentricity) + "): use \"xu\" for eccentric fibres");
        tables[int(v)] = build_convolution_table(params, table_source_of(v), shader_convolution_table_size(),
                                                 kConvolutionTableIntervals, std::max(1, threads));
    }
    std::vector<Lobes> results(queries.size());
    std::vector<char> converged(queries.size(), 1);
    std::atomic<size_t> next{0};
    std::atomic<int> done_slow{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto worker = [&] {
        for (size_t i = next++; i < queries.size(); i = next++) {
            try {
                bool ok = true;
                results[i] = evaluate(params, queries[i], tables, ok);
                converged[i] = ok;
            } catch (...) { // rethrown on the calling thread after the join
                std::lock_guard<std::mutex> lock(failure_mutex);
                if (!failure) failure = std::current_exception();
                next = queries.size();
                return;
            }
            if (is_reference(queries[i]) && slow >= 4) {
                int d = ++done_slow;
                err << "\reval: reference convolutions " + std::to_string(d) + "/" + std::to_string(slow) << std::flush;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (slow >= 4) err << "\n";
    if (failure) std::rethrow_exception(failure);
    for (size_t i = 0; i < queries.size(); ++i)
        if (!converged[i])
            err << "eval: warning: queries[" << i << "]: the reference quadrature reached its subdivision limit "
                << "or its budget of evaluations before its tolerance; the result may be less accurate (typical at a "
                   "viewer on the fibre axis)\n";

    if (format == EvalFormat::Table) {
        print_table(out, queries, results);
        return;
    }
    json answer = {{"results", json::array()}};
    for (const Lobes& l : results) answer["results"].push_back(lobes_json(l));
    out << answer.dump() << "\n";
}

} // namespace hairshade
