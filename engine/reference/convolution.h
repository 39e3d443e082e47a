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
    // Evaluations of S over both levels beyond which refinement stops and the result is returned with
    // converged = false. Ordinary convolutions take 10^4-10^5 and converge; near the fibre axis
    // (|theta_o| within ~0.01 degree of 90) the quadrature meets features it cannot resolve in double and
    // took up to 10^8 evaluations (minutes) before its piece limits ended it, unconverged all the same.
    long max_evaluations = 2'000'000;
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
