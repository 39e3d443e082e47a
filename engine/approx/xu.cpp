// C++ entry point to Xu's approximate convolution of glsl/hs_xu.glsl.
#include "approx/xu.h"

#include "glsl_mirror.h"

namespace hairshade {

static_assert(kMaxQuadratureIntervals == sl::HS_MAX_INTERVALS, "xu.h and glsl/hs_gaussian.glsl disagree");

Lobes convolve_xu(const FiberParams& p, const glm::dvec3& wo, const glm::dvec3& xi, double lambda, int m) {
    return sl::lobes_from(sl::hs_xu_convolve(sl::hs_fiber_from(p), glm::vec3(wo), glm::vec3(xi), float(lambda), m));
}

Lobes convolve_xu_improved(const FiberParams& p, const glm::dvec3& wo, const glm::dvec3& xi, double lambda) {
    return sl::lobes_from(
        sl::hs_xu_convolve_improved(sl::hs_fiber_from(p), glm::vec3(wo), glm::vec3(xi), float(lambda)));
}

} // namespace hairshade
