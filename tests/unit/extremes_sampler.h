// The extremes sweep's sampler, shared by the stability and extremes tests and the 10^6 benchmark:
// parameters over every valid range and its edges, and geometries with theta at +-90 degrees.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "lobes.h"
#include "scattering/fiber_params.h"
#include "scattering/marschner.h"

namespace hairshade::test {

inline double sweep_deg(double d) { return d * 3.14159265358979323846 / 180.0; }

struct Geometry {
    glm::dvec3 wo, xi;
    double lambda;
};

// n geometries: the first ones run through every combination of the extremes (theta_o, theta_xi at
// +-90 and just inside, lambda 0.01 and 2, dphi 0 and 180), the rest are random with half their
// angles and bandwidths at the extremes.
inline std::vector<Geometry> sweep_geometries(int n, unsigned seed) {
    const double theta_ext[] = {-90.0, -89.99, 89.99, 90.0};
    const double lambda_ext[] = {0.01, 2.0};
    std::vector<Geometry> out;
    for (double to : theta_ext)
        for (double tj : theta_ext)
            for (double lambda : lambda_ext)
                for (double dphi : {0.0, 180.0})
                    out.push_back({fiber_direction(sweep_deg(to), 0.3),
                                   fiber_direction(sweep_deg(tj), 0.3 + sweep_deg(dphi)), lambda});
    std::mt19937 rng(seed);
    auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    auto theta = [&] { return u(0, 1) < 0.5 ? theta_ext[int(u(0, 4)) % 4] : u(-90, 90); };
    while (int(out.size()) < n) {
        double to = theta(), tj = theta();
        double lambda = u(0, 1) < 0.5 ? lambda_ext[int(u(0, 2)) % 2] : std::exp(u(std::log(0.01), std::log(2.0)));
        double po = u(-180, 180), pj = u(0, 1) < 0.2 ? po + (u(0, 1) < 0.5 ? 0.0 : 180.0) : u(-180, 180);
        out.push_back(
            {fiber_direction(sweep_deg(to), sweep_deg(po)), fiber_direction(sweep_deg(tj), sweep_deg(pj)), lambda});
    }
    return out;
}

// Random parameters over every parameter's valid range (param_specs): each one at its lower or upper
// edge a quarter of the time each, else uniform. Half the time eta lies within 0.05 of where eta' crosses 2
// for a random theta_d in [0, 60] degrees (eta' = sqrt(eta^2 - sin^2 theta_d) / cos theta_d = 2 at
// eta^2 = 4 - 3 sin^2 theta_d). sigma_a per channel: 0, 20 (the range), 50 (the valid maximum) or
// uniform in [0, 20]. `circular`: eccentricity 1 (the table's fibres).
inline FiberParams random_extreme_params(std::mt19937& rng, bool circular = false) {
    auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    auto pick = [&](double lo, double hi) {
        double r = u(0, 1);
        return r < 0.25 ? lo : (r < 0.5 ? hi : u(lo, hi));
    };
    FiberParams p;
    for (const ParamSpec& s : param_specs())
        if (s.field) p.*s.field = pick(s.min, s.max);
    for (double& c : p.sigma_a) {
        double r = u(0, 1);
        c = r < 0.2 ? 0.0 : (r < 0.4 ? 20.0 : (r < 0.5 ? 50.0 : u(0, 20)));
    }
    if (u(0, 1) < 0.5) {
        // eta' = 2 at theta_d where sqrt(eta^2 - sin^2 theta_d) / cos theta_d = 2, i.e. eta^2 = 4 - 3 sin^2
        double s = std::sin(sweep_deg(u(0, 60)));
        p.eta = std::clamp(std::sqrt(4.0 - 3.0 * s * s) + u(-0.05, 0.05), 1.2, 2.0);
    }
    if (circular) p.eccentricity = 1.0;
    return p;
}

inline bool finite_lobes(const Lobes& l) {
    for (int p = 0; p < 3; ++p)
        for (int c = 0; c < 3; ++c)
            if (!std::isfinite(l.lobe(p)[c])) return false;
    return true;
}

inline bool non_negative(const Lobes& l) {
    for (int p = 0; p < 3; ++p)
        for (int c = 0; c < 3; ++c)
            if (l.lobe(p)[c] < 0.0) return false;
    return true;
}

inline std::string params_text(const FiberParams& p) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "eta %.6g alpha_R %.6g beta_R %.6g sigma_a (%.6g, %.6g, %.6g) a %.6g w_c %.6g delta_eta %.6g "
                  "k_G %.6g delta_h_M %.6g",
                  p.eta, p.alpha_R_deg, p.beta_R_deg, p.sigma_a[0], p.sigma_a[1], p.sigma_a[2], p.eccentricity,
                  p.w_c_deg, p.delta_eta, p.k_G, p.delta_h_M);
    return buf;
}

inline std::string vec_text(const glm::dvec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%.17g, %.17g, %.17g]", v.x, v.y, v.z);
    return buf;
}

} // namespace hairshade::test
