// std430 layouts of the shaders' storage buffers (glsl/hair_buffers.glsl, hair_radiance.glsl); their binding
// points are in glsl/hs_bindings.glsl.
#pragma once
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

} // namespace hairshade::gpu
