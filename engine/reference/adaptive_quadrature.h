// Adaptive Gauss-Kronrod (G7/K15) quadrature of vector-valued integrands with break points, on the node
// tables of Boost.Math: the engine of the brute-force reference.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

namespace hairshade {

template <int N>
using Values = std::array<double, N>;

struct QuadratureSettings {
    double rel_tol = 1e-6; // per component, relative to that component's scale
    double floor = 1e-3;   // a component's scale is at least floor x the largest component's
    double abs_tol = 0.0;  // errors below this are accepted whatever the result's size
    int max_pieces = 400;
    // Checked before each refinement: when it returns true the integral stops where it is, unconverged
    // (the nested reference's budget of evaluations over both levels). Empty: never.
    std::function<bool()> out_of_budget;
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

} // namespace quadrature_detail

// Integral of f over [a, b], split at the given break points (those outside (a, b) are ignored), refined
// globally as QUADPACK's QAG does: the piece with the largest error relative to the tolerance is halved
// until every component's summed G7/K15 difference is below rel_tol x its scale (the scale being at
// least floor x the largest component's) or below abs_tol, or max_pieces is reached or out_of_budget()
// says stop (then *converged = false).
template <int N, class F>
Values<N> integrate_adaptive(F f, double a, double b, std::vector<double> breaks, const QuadratureSettings& s,
                             bool* converged = nullptr) {
    struct Piece {
        double a, b;
        Values<N> value, error;
        double priority;
    };
    breaks.push_back(a);
    breaks.push_back(b);
    std::sort(breaks.begin(), breaks.end());
    std::vector<double> pts;
    for (double x : breaks)
        if (x >= a && x <= b && (pts.empty() || x - pts.back() > 1e-12 * (b - a))) pts.push_back(x);
    if (pts.back() < b) pts.push_back(b);

    auto evaluate = [&](double x0, double x1) {
        Piece p{x0, x1, {}, {}, 0.0};
        Values<N> g;
        quadrature_detail::k15<N>(f, x0, x1, p.value, g);
        for (int c = 0; c < N; ++c) p.error[size_t(c)] = std::abs(p.value[size_t(c)] - g[size_t(c)]);
        return p;
    };
    std::vector<Piece> pieces;
    for (size_t i = 0; i + 1 < pts.size(); ++i) pieces.push_back(evaluate(pts[i], pts[i + 1]));

    Values<N> tol{};
    auto totals = [&](Values<N>& value, Values<N>& error) {
        value.fill(0.0);
        error.fill(0.0);
        for (const Piece& p : pieces)
            for (int c = 0; c < N; ++c) {
                value[size_t(c)] += p.value[size_t(c)];
                error[size_t(c)] += p.error[size_t(c)];
            }
    };
    Values<N> value, error;
    bool ok = false;
    while (true) {
        totals(value, error);
        double largest = 0.0;
        for (int c = 0; c < N; ++c) largest = std::max(largest, std::abs(value[size_t(c)]));
        for (int c = 0; c < N; ++c)
            tol[size_t(c)] =
                std::max(s.rel_tol * std::max(std::abs(value[size_t(c)]), s.floor * largest), s.abs_tol) + 1e-300;
        ok = true;
        for (int c = 0; c < N; ++c) ok = ok && error[size_t(c)] <= tol[size_t(c)];
        if (ok || int(pieces.size()) >= s.max_pieces || (s.out_of_budget && s.out_of_budget())) break;
        size_t worst = 0;
        double worst_priority = -1.0;
        for (size_t i = 0; i < pieces.size(); ++i) {
            double pr = 0.0;
            for (int c = 0; c < N; ++c) pr = std::max(pr, pieces[i].error[size_t(c)] / tol[size_t(c)]);
            if (pr > worst_priority) {
                worst_priority = pr;
                worst = i;
            }
        }
        Piece w = pieces[worst];
        double m = 0.5 * (w.a + w.b);
        pieces[worst] = evaluate(w.a, m);
        pieces.push_back(evaluate(m, w.b));
    }
    if (converged) *converged = ok;
    return value;
}

} // namespace hairshade
