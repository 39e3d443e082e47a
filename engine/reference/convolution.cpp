// Brute-force convolution of the exact Marschner S with one Gaussian SRBF light (the reference).
#include "reference/convolution.h"

#include <cmath>
#include <functional>
#include <vector>

#include "glsl_mirror.h"
#include "reference/adaptive_quadrature.h"
#include "scattering/marschner.h"
#include "constants.h"

namespace hairshade {

namespace {

// Nested quadrature: theta in [-pi/2, pi/2] outside, phi over one period centred on phi_c inside.
// inner(theta) returns the phi break points and the integrand in phi; the measure cos theta is the
// caller's.
// abs_tol: the size below which a result counts as zero (without it a light that sees nothing would
// be refined until the pieces run out, chasing rounding in values of 1e-90).
template <int N, class Integrand, class PhiBreaks>
Values<N> nested_sphere(Integrand integrand, PhiBreaks phi_breaks, double phi_c,
                        const std::vector<double>& theta_breaks, double rel_tol, double abs_tol, bool& converged,
                        const std::function<bool()>& out_of_budget = {}) {
    QuadratureSettings inner_settings;
    inner_settings.rel_tol = 0.1 * rel_tol;
    inner_settings.abs_tol = 0.1 * abs_tol / kPi;
    inner_settings.out_of_budget = out_of_budget;
    QuadratureSettings outer_settings;
    outer_settings.rel_tol = rel_tol;
    outer_settings.abs_tol = abs_tol;
    outer_settings.out_of_budget = out_of_budget;
    auto outer = [&](double theta) {
        bool ok = true;
        Values<N> v = integrate_adaptive<N>([&](double phi) { return integrand(theta, phi); }, phi_c - kPi, phi_c + kPi,
                                            phi_breaks(theta), inner_settings, &ok);
        converged = converged && ok;
        return v;
    };
    bool ok = true;
    Values<N> r = integrate_adaptive<N>(outer, -0.5 * kPi, 0.5 * kPi, theta_breaks, outer_settings, &ok);
    converged = converged && ok;
    return r;
}

// Break points around a Gaussian feature: centre and +-1, +-3 standard deviations.
void add_feature(std::vector<double>& breaks, double centre, double sigma) {
    for (double k : {0.0, -1.0, 1.0, -3.0, 3.0}) breaks.push_back(centre + k * sigma);
}

// The same feature on a circle, mapped into [phi_c - pi, phi_c + pi].
void add_circular_feature(std::vector<double>& breaks, double phi_c, double centre, double sigma) {
    std::vector<double> local;
    add_feature(local, 0.0, std::min(sigma, kPi));
    for (double d : local) breaks.push_back(phi_c + std::remainder(centre + d - phi_c, 2.0 * kPi));
}

// The light's own break points in theta and (given theta) in phi.
struct LightFeatures {
    double theta_j, phi_j, kappa;
    void theta_breaks(std::vector<double>& b) const { add_feature(b, theta_j, std::sqrt(1.0 / kappa)); }
    void phi_breaks(std::vector<double>& b, double theta) const {
        double k = kappa * std::cos(theta) * std::cos(theta_j);
        if (k > 1e-3) add_circular_feature(b, phi_j, phi_j, 1.0 / std::sqrt(k));
    }
};

// theta and phi of a unit vector in the fibre frame (DESIGN §3), in double.
void angles_of(const glm::dvec3& n, double& theta, double& phi) {
    theta = std::asin(std::clamp(n.x, -1.0, 1.0));
    phi = (n.y == 0.0 && n.z == 0.0) ? 0.0 : std::atan2(n.z, n.y);
}

LightFeatures light_features(const glm::dvec3& xi_unit, double lambda) {
    LightFeatures l;
    angles_of(xi_unit, l.theta_j, l.phi_j);
    l.kappa = 2.0 / (lambda * lambda);
    return l;
}

} // namespace

ReferenceResult convolve_reference(const FiberParams& p, const glm::dvec3& wo_in, const glm::dvec3& xi, double lambda,
                                   const ReferenceSettings& settings) {
    const sl::HsFiber f = sl::hs_fiber_from(p);
    const glm::dvec3 wo = glm::normalize(wo_in);
    const glm::vec3 wo_f(wo);
    const glm::dvec3 xi_n = glm::normalize(xi);
    const LightFeatures light = light_features(xi_n, lambda);
    double theta_o, phi_o;
    angles_of(wo, theta_o, phi_o);

    std::vector<double> theta_breaks;
    light.theta_breaks(theta_breaks);
    for (int lobe = 0; lobe < 3; ++lobe) // M_p peaks at theta_i = 2 alpha_p - theta_o, sd 2 beta_p
        add_feature(theta_breaks, 2.0 * sl::hs_lobe_alpha(f, lobe) - theta_o, 2.0 * sl::hs_lobe_beta(f, lobe));

    auto phi_breaks = [&](double theta_i) {
        std::vector<double> b;
        light.phi_breaks(b, theta_i);
        float sin_td = float(std::sin(0.5 * (theta_o - theta_i)));
        float eta1 = sl::hs_bravais_eta1(f.eta, sin_td);
        // phi = phi_o - phi_i: R's kink and TT's centre at phi = pi, TT's range edges, TRT's caustics
        double tt_edge = 2.0 * std::asin(std::min(1.0, 1.0 / double(eta1)));
        double caustic = std::abs(sl::hs_caustic(eta1, f).phi);
        for (double phi : {kPi, tt_edge, -tt_edge, 0.0})
            b.push_back(light.phi_j + std::remainder(phi_o - phi - light.phi_j, 2.0 * kPi));
        add_circular_feature(b, light.phi_j, phi_o - caustic, f.w_c);
        add_circular_feature(b, light.phi_j, phi_o + caustic, f.w_c);
        return b;
    };

    long evaluations = 0;
    auto integrand = [&](double theta_i, double phi_i) {
        Values<9> v{};
        double cos_i = std::cos(theta_i);
        glm::dvec3 wi = fiber_direction(theta_i, phi_i);
        double weight = std::exp(2.0 * (glm::dot(wi, xi_n) - 1.0) / (lambda * lambda)) * cos_i * cos_i;
        if (weight < 1e-300) return v;
        ++evaluations;
        sl::HsLobes s = sl::hs_marschner(glm::vec3(wi), wo_f, f);
        const glm::vec3* lobes[3] = {&s.R, &s.TT, &s.TRT};
        for (int l = 0; l < 3; ++l)
            for (int c = 0; c < 3; ++c) v[size_t(3 * l + c)] = weight * double((*lobes[l])[c]);
        return v;
    };

    ReferenceResult result;
    // zero level: 1e-12 of what a unit S would return under this light (S is of order 1 where lit)
    double zero_level = 1e-12 * 2.0 * kPi * lambda * lambda;
    auto out_of_budget = [&] { return evaluations > settings.max_evaluations; };
    Values<9> sum = nested_sphere<9>(integrand, phi_breaks, light.phi_j, theta_breaks, settings.rel_tol,
                                     settings.rel_tol * zero_level, result.converged, out_of_budget);
    for (int l = 0; l < 3; ++l)
        result.lobes.lobe(l) = glm::dvec3(sum[size_t(3 * l)], sum[size_t(3 * l + 1)], sum[size_t(3 * l + 2)]);
    result.evaluations = evaluations;
    return result;
}

double reference_srbf_integral(const glm::dvec3& xi, double lambda, double rel_tol) {
    const glm::dvec3 xi_n = glm::normalize(xi);
    const LightFeatures light = light_features(xi_n, lambda);
    std::vector<double> theta_breaks;
    light.theta_breaks(theta_breaks);
    auto phi_breaks = [&](double theta) {
        std::vector<double> b;
        light.phi_breaks(b, theta);
        return b;
    };
    auto integrand = [&](double theta, double phi) {
        glm::dvec3 w = fiber_direction(theta, phi);
        return Values<1>{std::exp(2.0 * (glm::dot(w, xi_n) - 1.0) / (lambda * lambda)) * std::cos(theta)};
    };
    bool converged = true;
    return nested_sphere<1>(integrand, phi_breaks, light.phi_j, theta_breaks, rel_tol, 0.0, converged)[0];
}

} // namespace hairshade
