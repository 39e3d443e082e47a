// Helpers shared by the unit tests: the shader mirror, degree conversion and simple quadrature.
#pragma once
#include <cmath>
#include <functional>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "glsl_mirror.h"
#include "constants.h"

namespace hairshade::test {

inline double deg(double d) { return d * kPi / 180.0; }

// Adaptive Gauss-Kronrod integral of a scalar function, tight tolerance.
inline double integrate(const std::function<double(double)>& f, double a, double b, double tol = 1e-10) {
    return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(f, a, b, 15, tol);
}

inline bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
inline bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace hairshade::test
