// Gaussian SRBF lights in Xu's form (seed §1, §3; DESIGN §3-4): C++ entry points to glsl/hs_srbf.glsl,
// the circular Gaussian's exact and narrow integrals, and the Legendre-series view of seed §1.
#pragma once
#include <vector>

#include <glm/vec3.hpp>

namespace hairshade {

// G(w; xi, lambda) = exp(2 (w.xi - 1) / lambda^2).
double srbf_eval(const glm::dvec3& w, const glm::dvec3& xi, double lambda);
double srbf_integral(double lambda);

// G1 G2 = amplitude * G(w; xi, lambda).
struct SrbfProduct {
    double amplitude;
    glm::dvec3 xi;
    double lambda;
};
SrbfProduct srbf_product(const glm::dvec3& xi1, double l1, const glm::dvec3& xi2, double l2);

// Integral over S^2 of G1 G2, closed form (seed §1 with DESIGN §4.3).
double srbf_convolution(const glm::dvec3& xi1, double l1, const glm::dvec3& xi2, double l2);

// Circular Gaussian g^c(x; mu, lambda) = exp(2 (cos(x - mu) - 1) / lambda^2): exact integral over a
// period, 2 pi e^{-2/lambda^2} I0(2/lambda^2) (DESIGN §4.7), and Xu's narrow form sqrt(pi) lambda.
double circular_gaussian_integral(double lambda);
double circular_gaussian_integral_narrow(double lambda);

// Volume of S^m, 2 pi^{(m+1)/2} / Gamma((m+1)/2) (DESIGN §4.1), and the dimension of the degree-l
// spherical harmonics on S^m, (2l + m - 1)(l + m - 2)! / (l! (m - 1)!) (DESIGN §4.2).
double sphere_volume(int m);
double harmonic_dimension(int m, int l);

// Legendre coefficients G_l (P_l(1) = 1) of t -> exp(2 (t - 1) / lambda^2), l = 0..l_max, by quadrature.
std::vector<double> srbf_legendre_coefficients(double lambda, int l_max);

// The seed §1 series sum_l G_l H_l Omega_2 / d_{2,l} P_l(xi1 . xi2), truncated at l_max.
double srbf_convolution_legendre(const glm::dvec3& xi1, double l1, const glm::dvec3& xi2, double l2, int l_max);

} // namespace hairshade
