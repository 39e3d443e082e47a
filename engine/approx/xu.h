// Xu et al. 2011's approximate convolution of S with one Gaussian SRBF light (glsl/hs_xu.glsl on the CPU).
#pragma once
#include <glm/vec3.hpp>

#include "lobes.h"
#include "scattering/fiber_params.h"

namespace hairshade {

constexpr int kDefaultQuadratureIntervals = 4; // m of seed §3.2
constexpr int kMaxQuadratureIntervals = 8;     // HS_MAX_INTERVALS

// I(wo; xi, lambda) per lobe by Xu's method, m longitudinal quadrature intervals (2..8; m = 1 has no
// interior sample, so the integrand vanishes at both ends and the result is 0).
Lobes convolve_xu(const FiberParams& p, const glm::dvec3& wo, const glm::dvec3& xi, double lambda,
                  int m = kDefaultQuadratureIntervals);

// Xu's variants (issue 14 §2): the seed's (seed §3 as written, with DESIGN §4's corrections) and the improved one
// (glsl/hs_xu_improved.glsl: least-squares R, TT with compact support, Gauss-Hermite about the exact product's peak).
enum class XuVariant { Seed, Improved };

// I(wo; xi, lambda) per lobe by the improved variant (no m: its longitudinal rule has three points).
Lobes convolve_xu_improved(const FiberParams& p, const glm::dvec3& wo, const glm::dvec3& xi, double lambda);

} // namespace hairshade
