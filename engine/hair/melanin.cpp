// The melanin mapping of d'Eon et al. 2011 and its non-negative least-squares inverse.
#include "hair/melanin.h"

#include <algorithm>

namespace hairshade {

namespace {

// Absorption per unit concentration and unit fibre radius, RGB (d'Eon et al. 2011).
constexpr std::array<double, 3> kEumelanin = {0.419, 0.697, 1.37};
constexpr std::array<double, 3> kPheomelanin = {0.187, 0.4, 1.05};

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

} // namespace

std::array<double, 3> sigma_a_from_melanin(const Melanin& m) {
    std::array<double, 3> s{};
    for (int c = 0; c < 3; ++c)
        s[size_t(c)] = m.eumelanin * kEumelanin[size_t(c)] + m.pheomelanin * kPheomelanin[size_t(c)];
    return s;
}

Melanin melanin_from_sigma_a(const std::array<double, 3>& sigma_a) {
    // 2x2 normal equations; when a concentration comes out negative, the best fit with it at 0
    const double ee = dot(kEumelanin, kEumelanin), pp = dot(kPheomelanin, kPheomelanin),
                 ep = dot(kEumelanin, kPheomelanin);
    const double es = dot(kEumelanin, sigma_a), ps = dot(kPheomelanin, sigma_a);
    const double det = ee * pp - ep * ep;
    Melanin m{(pp * es - ep * ps) / det, (ee * ps - ep * es) / det};
    if (m.eumelanin >= 0.0 && m.pheomelanin >= 0.0) return m;
    Melanin only_eu{std::max(0.0, es / ee), 0.0}, only_pheo{0.0, std::max(0.0, ps / pp)};
    auto residual = [&](const Melanin& x) {
        std::array<double, 3> s = sigma_a_from_melanin(x);
        double r = 0.0;
        for (int c = 0; c < 3; ++c) r += (s[size_t(c)] - sigma_a[size_t(c)]) * (s[size_t(c)] - sigma_a[size_t(c)]);
        return r;
    };
    return residual(only_eu) <= residual(only_pheo) ? only_eu : only_pheo;
}

} // namespace hairshade
