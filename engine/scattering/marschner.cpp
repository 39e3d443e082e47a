// C++ entry point to the exact Marschner model of glsl/hs_marschner.glsl.
#include "scattering/marschner.h"

#include <cmath>

#include "glsl_mirror.h"

namespace hairshade {

Lobes marschner_S(const FiberParams& p, const glm::dvec3& wi, const glm::dvec3& wo) {
    return sl::lobes_from(sl::hs_marschner(glm::vec3(wi), glm::vec3(wo), sl::hs_fiber_from(p)));
}

glm::dvec3 fiber_direction(double theta, double phi) {
    return {std::sin(theta), std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi)};
}

} // namespace hairshade
