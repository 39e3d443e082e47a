// The brute-force reference: I(wo; xi, lambda) = integral of G(wi; xi, lambda) S(wi, wo) cos theta_i dwi
// of the exact S, by nested adaptive Gauss-Kronrod quadrature over theta_i and phi_i.
#pragma once
#include <glm/vec3.hpp>

#include "lobes.h"
#include "scattering/fiber_params.h"

namespace hairshade {

struct ReferenceSettings {
    // Relative tolerance of each quadrature level (tests/unit/test_reference.cpp shows that the default
    // agrees with a 100x tighter run to 1e-4 relative).
    double rel_tol = 1e-5;
};

struct ReferenceResult {
    Lobes lobes;
    bool converged = true; // false when some piece hit the subdivision limit
    long evaluations = 0;  // evaluations of S
};

ReferenceResult convolve_reference(const FiberParams& p, const glm::dvec3& wo, const glm::dvec3& xi, double lambda,
                                   const ReferenceSettings& settings = {});

// Integral over the sphere of G(w; xi, lambda) alone, by the same nested quadrature and light-aligned
// break points as convolve_reference: checked against the closed form in the tests.
double reference_srbf_integral(const glm::dvec3& xi, double lambda, double rel_tol = 1e-5);

} // namespace hairshade
