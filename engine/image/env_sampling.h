// The environment as images and directions: a latitude-longitude image of a radiance function (the
// background), and the cube-map directions with solid angles that the reference method sums over.
#pragma once
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "image/image.h"

namespace hairshade {

struct EnvironmentMap;

// A latitude-longitude RGB image of a radiance function (glsl/hs_display.glsl's mapping), each texel
// the mean of 2 x 2 samples.
Image equirect_image(const std::function<glm::vec3(const glm::vec3&)>& radiance, int width, int height);

// One direction of the reference method: a cube-map texel's centre and its radiance times its
// solid angle (radiance the mean of 3 x 3 samples over the texel).
struct EnvDirection {
    glm::vec3 direction;
    glm::vec3 radiance_solid_angle;
};

// 6 n^2 cube-map directions with n = round(sqrt(count / 6)) (6,144 gives 32 x 32 a face, as Ren et al.'s
// reference); their solid angles sum to 4 pi.
std::vector<EnvDirection> cube_directions(const std::function<glm::vec3(const glm::vec3&)>& radiance, int count);

// The same directions for a latitude-longitude map: every map texel's power (radiance x solid angle)
// goes to the cube texel its direction falls in, so that no texel is missed or sampled twice.
std::vector<EnvDirection> cube_directions(const EnvironmentMap& map, int count);

} // namespace hairshade
