// The exact Marschner 2003 scattering function S(wi, wo) per lobe (DESIGN §3), evaluated by the shared
// shader math in glsl/hs_marschner.glsl.
#pragma once
#include <glm/vec3.hpp>

#include "lobes.h"
#include "scattering/fiber_params.h"

namespace hairshade {

// S per lobe, 1/cos^2 theta_d included; wi and wo are unit vectors in the fibre frame (u = +x, the major
// axis along +y).
Lobes marschner_S(const FiberParams& p, const glm::dvec3& wi, const glm::dvec3& wo);

// Direction of (theta, phi) in the fibre frame: (sin theta, cos theta cos phi, cos theta sin phi).
glm::dvec3 fiber_direction(double theta, double phi);

} // namespace hairshade
