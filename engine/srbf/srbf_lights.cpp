// SRBF light sets: the studio preset, their JSON, and the radiance they sum to.
#include "srbf/srbf_lights.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "glsl_mirror.h"
#include "input_error.h"

namespace hairshade {

std::vector<SrbfLight> studio_lights(int count) {
    if (count < 1 || count > 128)
        throw InputError("the number of lights must be 1 .. 128 (got " + std::to_string(count) + ")");
    std::vector<SrbfLight> base = {
        {glm::normalize(glm::vec3(0.55f, 0.55f, 0.65f)), 0.25f, {9.0f, 8.4f, 7.6f}},     // key, warm, front right
        {glm::normalize(glm::vec3(-0.75f, 0.15f, 0.55f)), 0.6f, {0.9f, 1.0f, 1.2f}},     // fill, cool, left
        {glm::normalize(glm::vec3(-0.15f, 0.45f, -0.85f)), 0.2f, {14.0f, 14.0f, 14.0f}}, // rim, behind
        {glm::vec3(0.0f, 1.0f, 0.0f), 1.4f, {0.35f, 0.45f, 0.65f}},                      // sky
        {glm::vec3(0.0f, -1.0f, 0.0f), 1.2f, {0.12f, 0.1f, 0.08f}},                      // ground bounce
    };
    base.resize(size_t(std::min(count, 5)));
    // the rest: a Fibonacci spiral of dim, medium-width lights, so that N can grow like a fit's
    int extra = count - int(base.size());
    for (int i = 0; i < extra; ++i) {
        float y = 1.0f - 2.0f * (float(i) + 0.5f) / float(extra);
        float r = std::sqrt(std::max(0.0f, 1.0f - y * y));
        float a = 2.3999632f * float(i);
        float tint = 0.5f + 0.5f * std::sin(1.7f * float(i));
        base.push_back({glm::vec3(r * std::cos(a), y, r * std::sin(a)), 0.45f,
                        glm::vec3(0.25f + 0.1f * tint, 0.25f, 0.3f - 0.1f * tint)});
    }
    return base;
}

namespace {

glm::vec3 vec3_field(const nlohmann::json& e, const char* key, const std::string& where) {
    if (!e.contains(key) || !e[key].is_array() || e[key].size() != 3)
        throw InputError(where + "." + key + " must be an array of three numbers");
    glm::vec3 v;
    for (int c = 0; c < 3; ++c) {
        if (!e[key][c].is_number()) throw InputError(where + "." + key + " must be an array of three numbers");
        v[c] = e[key][c].get<float>();
        if (!std::isfinite(v[c])) throw InputError(where + "." + key + " is not finite");
    }
    return v;
}

} // namespace

std::vector<SrbfLight> lights_from_json(const nlohmann::json& j, const std::string& where) {
    if (!j.is_object() || !j.contains("srbf") || !j["srbf"].is_array())
        throw InputError(where + ": expected {\"srbf\": [{\"xi\": [x,y,z], \"lambda\": l, \"L\": [r,g,b]}, ...]}");
    std::vector<SrbfLight> out;
    const nlohmann::json& list = j["srbf"];
    if (list.empty() || list.size() > 128)
        throw InputError(where + ": 1 .. 128 lights expected, got " + std::to_string(list.size()));
    for (size_t i = 0; i < list.size(); ++i) {
        std::string at = where + ".srbf[" + std::to_string(i) + "]";
        const nlohmann::json& e = list[i];
        if (!e.is_object()) throw InputError(at + " must be an object");
        SrbfLight l;
        l.xi = vec3_field(e, "xi", at);
        float len = glm::length(l.xi);
        if (!(len > 1e-6f)) throw InputError(at + ".xi must not be zero");
        l.xi /= len;
        if (!e.contains("lambda") || !e["lambda"].is_number()) throw InputError(at + ".lambda must be a number");
        l.lambda = e["lambda"].get<float>();
        if (!(l.lambda > 0.0f && l.lambda <= 8.0f)) throw InputError(at + ".lambda must be in (0, 8]");
        l.L = vec3_field(e, "L", at);
        if (l.L.x < 0.0f || l.L.y < 0.0f || l.L.z < 0.0f) throw InputError(at + ".L must not be negative");
        out.push_back(l);
    }
    return out;
}

nlohmann::json lights_to_json(const std::vector<SrbfLight>& lights) {
    nlohmann::json list = nlohmann::json::array();
    for (const SrbfLight& l : lights)
        list.push_back({{"xi", {l.xi.x, l.xi.y, l.xi.z}}, {"lambda", l.lambda}, {"L", {l.L.x, l.L.y, l.L.z}}});
    return {{"srbf", list}};
}

glm::vec3 srbf_radiance(const std::vector<SrbfLight>& lights, const glm::vec3& w) {
    glm::vec3 sum(0.0f);
    for (const SrbfLight& l : lights) sum += l.L * sl::hs_srbf(w, l.xi, l.lambda);
    return sum;
}

} // namespace hairshade
