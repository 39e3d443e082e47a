// Gaussian SRBF lights: the light type, the studio preset, their JSON and the radiance they sum to.
#pragma once
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json_fwd.hpp>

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

} // namespace hairshade
