// glsl/hs_transmittance.glsl compiled as C++17 over GLM: the CPU mirror of the self-shadowing march (DESIGN §6).
// Like glsl_mirror.h, its types live in an anonymous namespace and never cross a .cpp boundary.
#pragma once
#include <glm/glm.hpp>

namespace hairshade::sl {

// Host side of the density lookup hs_transmittance.glsl declares for GLSL: sample_density of the volume
// a DensityBinding binds on the calling thread (0 when none is bound). Defined in hair/density_volume.cpp.
float hs_density_lod(glm::vec3 uvw, float level);

namespace {
using namespace glm;
#ifndef HS_OUT
#define HS_OUT(T) T&
#endif
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-variable"
#include "hs_transmittance.glsl"
#pragma GCC diagnostic pop
} // namespace
} // namespace hairshade::sl
