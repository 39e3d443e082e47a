// Adaptive Gauss-Kronrod (G7/K15) quadrature of vector-valued integrands with break points, on the node
// tables of Boost.Math: the engine of the brute-force reference.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

namespace hairshade {

template <int N>
using Values = std::array<double, N>;

struct QuadratureSettings {
    double rel_tol = 1e-6;  // per component, relative to that component's scale
    double floor = 1e-3;    // a component's scale is at least floor x the largest component's
    int max_depth = 18;
};

namespace quadrature_detail {

// K15 nodes (positive half, 0 first), K15 weights and the weights of the embedded G7 rule.
struct Rule {
    std::array<double, 8> x;
    std::array<double, 8> wk;
    std::array<double, 8> wg; // 0 where a K15 node is not a G7 node
};

inline const Rule& rule() {
    static const Rule r = [] {
        Rule out{};
        const auto& xk = boost::math::quadrature::gauss_kronrod<double, 15>::abscissa();
        const auto& wk = boost::math::quadrature::gauss_kronrod<double, 15>::weights();
        const auto& xg = boost::math::quadrature::gauss<double, 7>::abscissa();
        const auto& wg = boost::math::quadrature::gauss<double, 7>::weights();
        for (int i = 0; i < 8; ++i) {
            out.x[size_t(i)] = xk[size_t(i)];
            out.wk[size_t(i)] = wk[size_t(i)];
            out.wg[size_t(i)] = 0.0;
            for (size_t j = 0; j < xg.size(); ++j)
                if (std::abs(xg[j] - xk[size_t(i)]) < 1e-12) out.wg[size_t(i)] = wg[j];
        }
        return out;
    }();
    return r;
}

template <int N, class F>
void k15(F& f, double a, double b, Values<N>& kronrod, Values<N>& gauss) {
    const Rule& r = rule();
    double c = 0.5 * (a + b), h = 0.5 * (b - a);
    kronrod.fill(0.0);
    gauss.fill(0.0);
    for (int i = 0; i < 8; ++i) {
        int nodes = i == 0 ? 1 : 2;
        for (int s = 0; s < nodes; ++s) {
            double x = s == 0 ? c + h * r.x[size_t(i)] : c - h * r.x[size_t(i)];
            Values<N> v = f(x);
            for (int k = 0; k < N; ++k) {
                kronrod[size_t(k)] += r.wk[size_t(i)] * v[size_t(k)] * h;
                gauss[size_t(k)] += r.wg[size_t(i)] * v[size_t(k)] * h;
            }
        }
    }
}

template <int N, class F>
void adapt(F& f, double a, double b, const Values<N>& tol, int depth, int max_depth, Values<N>& sum,
           bool& converged) {
    Values<N> k, g;
    k15<N>(f, a, b, k, g);
    bool ok = true;
    for (int c = 0; c < N; ++c) ok = ok && std::abs(k[size_t(c)] - g[size_t(c)]) <= tol[size_t(c)];
    if (ok || depth >= max_depth) {
        if (!ok) converged = false;
        for (int c = 0; c < N; ++c) sum[size_t(c)] += k[size_t(c)];
        return;
    }
    Values<N> half;
    for (int c = 0; c < N; ++c) half[size_t(c)] = 0.5 * tol[size_t(c)];
    double m = 0.5 * (a + b);
    adapt<N>(f, a, m, half, depth + 1, max_depth, sum, converged);
    adapt<N>(f, m, b, half, depth + 1, max_depth, sum, converged);
}

} // namespace quadrature_detail

// Integral of f over [a, b], split at the given break points (those outside (a, b) are ignored).
// Each piece is refined until every component's G7/K15 difference is below its share of
// rel_tol x scale, the scales coming from a first pass over the pieces.
template <int N, class F>
Values<N> integrate_adaptive(F f, double a, double b, std::vector<double> breaks, const QuadratureSettings& s,
                             bool* converged = nullptr) {
    breaks.push_back(a);
    breaks.push_back(b);
    std::sort(breaks.begin(), breaks.end());
    std::vector<double> pts;
    for (double x : breaks)
        if (x >= a && x <= b && (pts.empty() || x - pts.back() > 1e-12 * (b - a))) pts.push_back(x);
    if (pts.back() < b) pts.push_back(b);

    // first pass: magnitudes per component
    Values<N> scale{};
    Values<N> k, g;
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
        quadrature_detail::k15<N>(f, pts[i], pts[i + 1], k, g);
        for (int c = 0; c < N; ++c) scale[size_t(c)] += std::abs(k[size_t(c)]);
    }
    double largest = *std::max_element(scale.begin(), scale.end());
    Values<N> sum{};
    bool ok = true;
    if (largest == 0.0) {
        if (converged) *converged = true;
        return sum;
    }
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
        Values<N> tol;
        double share = (pts[i + 1] - pts[i]) / (b - a);
        for (int c = 0; c < N; ++c)
            tol[size_t(c)] = s.rel_tol * std::max(scale[size_t(c)], s.floor * largest) * std::max(share, 0.05);
        quadrature_detail::adapt<N>(f, pts[i], pts[i + 1], tol, 0, s.max_depth, sum, ok);
    }
    if (converged) *converged = ok;
    return sum;
}

} // namespace hairshade
