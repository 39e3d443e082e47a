// The lighting a frame sees: Gaussian SRBF lights, the environment they stand for as a latitude-longitude
// image (background), and the environment's directions with solid angles (the reference method).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json_fwd.hpp>

#include "image/image.h"

namespace hairshade {

// G(w) = L exp(2 (w.xi - 1) / lambda^2), xi in world coordinates (y up)   DESIGN §3
struct SrbfLight {
    glm::vec3 xi{0.0f, 1.0f, 0.0f};
    float lambda = 0.5f;
    glm::vec3 L{1.0f};
};

// A fixed studio-like set for tests and the default scene until environment maps are fitted: a key,
// a fill, a rim, a sky and a ground bounce, then (count > 5) dim lights spread over the sphere.
// count 1 .. 128.
std::vector<SrbfLight> studio_lights(int count);

// {"srbf": [{"xi": [x,y,z], "lambda": l, "L": [r,g,b]}, ...]}; xi normalised; throws InputError naming
// the entry and field that is missing, non-finite or out of range (lambda in (0, 8], L >= 0).
std::vector<SrbfLight> lights_from_json(const nlohmann::json& j, const std::string& where);
nlohmann::json lights_to_json(const std::vector<SrbfLight>& lights);

// The radiance of the light set in direction w.
glm::vec3 srbf_radiance(const std::vector<SrbfLight>& lights, const glm::vec3& w);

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
struct EnvironmentMap;
std::vector<EnvDirection> cube_directions(const EnvironmentMap& map, int count);

} // namespace hairshade
