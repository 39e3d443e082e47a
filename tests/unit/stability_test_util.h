// Shared by the stability tests: scripts/stability_report.py's error measure and the cells it maps.
#pragma once
#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

#include "approx/convolution_table.h"
#include "approx/xu.h"
#include "lobes.h"
#include "mirror_test_util.h"
#include "reference/convolution.h"
#include "scattering/fiber_params.h"
#include "scattering/marschner.h"

namespace hairshade::test {

// issue 2's floor (scripts/reports/xu_accuracy.md), as the report uses it: 1e-3 x the median reference
// total of its 1500 Table 1 samples.
constexpr double kStabilityFloor = 5.849e-6;

inline double luminance(const glm::dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

// One cell of the map: viewer at phi_o = 0, the light's centre at phi = dphi (angles in degrees).
struct Cell {
    FiberParams p;
    double theta_o_deg, theta_xi_deg, dphi_deg, lambda;
    glm::dvec3 wo() const { return fiber_direction(deg(theta_o_deg), 0.0); }
    glm::dvec3 xi() const { return fiber_direction(deg(theta_xi_deg), deg(dphi_deg)); }
};

// The report's tolerance for the reference (1e-4 relative, far below the errors measured).
inline Lobes reference_at(const Cell& c) {
    ReferenceSettings s;
    s.rel_tol = 1e-4;
    return convolve_reference(c.p, c.wo(), c.xi(), c.lambda, s).lobes;
}

// |Y_fast - Y_ref| of a lobe (3: the total) over max(Y_ref,total, floor): the report's error.
inline double stability_error(const Lobes& fast, const Lobes& ref, int lobe = 3) {
    auto y = [&](const Lobes& l) { return luminance(lobe == 3 ? l.total() : l.lobe(lobe)); };
    return std::abs(y(fast) - y(ref)) / std::max(luminance(ref.total()), kStabilityFloor);
}

// Signed error of the total, (fast - ref) / max(ref, floor).
inline double signed_error(const Lobes& fast, const Lobes& ref) {
    return (luminance(fast.total()) - luminance(ref.total())) / std::max(luminance(ref.total()), kStabilityFloor);
}

} // namespace hairshade::test
