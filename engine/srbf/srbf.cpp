// Gaussian SRBF math: mirror entry points, sphere volumes, harmonic dimensions and Legendre series.
#include "srbf/srbf.h"

#include <cmath>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/legendre.hpp>

#include "constants.h"
#include "glsl_mirror.h"

namespace hairshade {

double srbf_eval(const glm::dvec3& w, const glm::dvec3& xi, double lambda) {
    return sl::hs_srbf(glm::vec3(w), glm::vec3(xi), float(lambda));
}

double srbf_integral(double lambda) { return sl::hs_srbf_integral(float(lambda)); }

SrbfProduct srbf_product(const glm::dvec3& xi1, double l1, const glm::dvec3& xi2, double l2) {
    sl::HsSrbfProduct p = sl::hs_srbf_product(glm::vec3(xi1), float(l1), glm::vec3(xi2), float(l2));
    return {p.amplitude, glm::dvec3(p.xi), p.lambda};
}

double srbf_convolution(const glm::dvec3& xi1, double l1, const glm::dvec3& xi2, double l2) {
    return sl::hs_srbf_convolution(glm::vec3(xi1), float(l1), glm::vec3(xi2), float(l2));
}

double circular_gaussian_integral(double lambda) { return sl::hs_gc_integral(sl::hs_gc_kappa(float(lambda))); }

double circular_gaussian_integral_narrow(double lambda) { return sl::hs_gc_integral_narrow(float(lambda)); }

double sphere_volume(int m) { return 2.0 * std::pow(kPi, 0.5 * (m + 1)) / std::tgamma(0.5 * (m + 1)); }

double harmonic_dimension(int m, int l) {
    if (l == 0) return 1.0;
    // (2l + m - 1) (l + m - 2)! / (l! (m - 1)!)
    return (2.0 * l + m - 1) * std::exp(std::lgamma(l + m - 1.0) - std::lgamma(l + 1.0) - std::lgamma(double(m)));
}

std::vector<double> srbf_legendre_coefficients(double lambda, int l_max) {
    const double kappa = 2.0 / (lambda * lambda);
    std::vector<double> g(size_t(l_max) + 1);
    for (int l = 0; l <= l_max; ++l) {
        auto f = [&](double t) { return std::exp(kappa * (t - 1.0)) * boost::math::legendre_p(l, t); };
        double integral = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, -1.0, 1.0, 12, 1e-13);
        g[size_t(l)] = 0.5 * (2.0 * l + 1.0) * integral;
    }
    return g;
}

double srbf_convolution_legendre(const glm::dvec3& xi1, double l1, const glm::dvec3& xi2, double l2, int l_max) {
    std::vector<double> g = srbf_legendre_coefficients(l1, l_max);
    std::vector<double> h = srbf_legendre_coefficients(l2, l_max);
    double c = glm::dot(xi1, xi2);
    double sum = 0.0;
    for (int l = 0; l <= l_max; ++l)
        sum +=
            g[size_t(l)] * h[size_t(l)] * sphere_volume(2) / harmonic_dimension(2, l) * boost::math::legendre_p(l, c);
    return sum;
}

} // namespace hairshade
