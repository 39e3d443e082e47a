// The shader math of glsl/ compiled as C++17 over GLM: the CPU mirror that tests run (DESIGN §6).
// Its types live in an anonymous namespace (one copy per translation unit), so they never cross a
// .cpp boundary: engine interfaces take FiberParams and return Lobes instead.
#pragma once
#include <glm/glm.hpp>

#include "lobes.h"
#include "scattering/fiber_params.h"

namespace hairshade::sl {

// Host side of the table lookups hs_tables.glsl declares for GLSL (defined in approx/xu_tables.cpp).
float hs_table_C(int k, glm::vec2 uv);
glm::vec3 hs_table_K_TT(glm::vec2 uv);
glm::vec3 hs_table_K_TRT(glm::vec2 uv);
// Host side of the convolution table's lookup hs_conv_table.glsl declares (approx/convolution_table.cpp).
glm::vec3 hs_ct_fetch(int block, glm::vec3 uvw);

namespace {
using namespace glm;
#define HS_OUT(T) T&
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-variable"
#include "hs_srbf.glsl"
#include "hs_xu.glsl"
#include "hs_shading.glsl"
#include "hs_display.glsl"
#include "hs_conv_table.glsl"

inline float radians_of(double degrees) { return float(degrees * 0.017453292519943295); }

// FiberParams (degrees, double) to the shader's HsFiber (radians, float).
inline HsFiber hs_fiber_from(const FiberParams& p) {
    HsFiber f;
    f.eta = float(p.eta);
    f.alpha_R = radians_of(p.alpha_R_deg);
    f.beta_R = radians_of(p.beta_R_deg);
    f.sigma_a = vec3(float(p.sigma_a[0]), float(p.sigma_a[1]), float(p.sigma_a[2]));
    f.eccentricity = float(p.eccentricity);
    f.w_c = radians_of(p.w_c_deg);
    f.delta_eta = float(p.delta_eta);
    f.k_G = float(p.k_G);
    f.delta_h_M = float(p.delta_h_M);
    return f;
}

inline Lobes lobes_from(const HsLobes& l) {
    Lobes out;
    out.R = glm::dvec3(l.R);
    out.TT = glm::dvec3(l.TT);
    out.TRT = glm::dvec3(l.TRT);
    return out;
}
#pragma GCC diagnostic pop
} // namespace
} // namespace hairshade::sl
