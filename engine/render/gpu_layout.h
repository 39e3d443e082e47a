// The C++ mirrors of the shaders' buffer layouts: std430 storage records (glsl/hair_buffers.glsl,
// hair_radiance.glsl) and the std140 fibre block; their binding points are in glsl/hs_bindings.glsl.
#pragma once
#include <cstddef>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "hs_bindings.glsl"

namespace hairshade::gpu {

struct Point {
    glm::vec4 position_radius;
    glm::vec4 tangent_strand;
};
struct Strand {
    glm::vec4 modifiers;
    glm::vec4 major_axis;
};
struct Light {
    glm::vec4 xi_lambda;
    glm::vec4 radiance;
};
struct Direction {
    glm::vec4 direction;
    glm::vec4 radiance;
};
static_assert(sizeof(Point) == 32 && sizeof(Strand) == 32 && sizeof(Light) == 32 && sizeof(Direction) == 32);

// uniform HsFiberBlock { HsFiber u_fiber; } at HS_BINDING_FIBER (HsFiber: glsl/hs_marschner.glsl) in std140:
// the vec3 starts on 16 bytes, the floats around it pack, the struct rounds up to 16 bytes.
struct FiberBlock {
    float eta, alpha_R, beta_R, pad0;
    glm::vec3 sigma_a;
    float eccentricity;
    float w_c, delta_eta, k_G, delta_h_M;
};
static_assert(sizeof(FiberBlock) == 48);
static_assert(offsetof(FiberBlock, eta) == 0 && offsetof(FiberBlock, alpha_R) == 4 &&
              offsetof(FiberBlock, beta_R) == 8);
static_assert(offsetof(FiberBlock, sigma_a) == 16 && offsetof(FiberBlock, eccentricity) == 28);
static_assert(offsetof(FiberBlock, w_c) == 32 && offsetof(FiberBlock, delta_eta) == 36 &&
              offsetof(FiberBlock, k_G) == 40 && offsetof(FiberBlock, delta_h_M) == 44);

} // namespace hairshade::gpu
