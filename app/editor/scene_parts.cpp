// Scene parts through build_scene with stand-ins.
#include "scene_parts.h"

namespace hairshade {

namespace {

const nlohmann::json kStandInHair = {{"procedural", {{"style", "sheet"}, {"strands", 1}, {"segments", 1}}}};
const nlohmann::json kStandInLights = {{"preset", "studio"}, {"count", 1}};

} // namespace

nlohmann::json only_parts(const nlohmann::json& scene, std::initializer_list<const char*> parts) {
    nlohmann::json out = nlohmann::json::object();
    for (const char* p : parts)
        if (scene.contains(p)) out[p] = scene[p];
    return out;
}

Scene build_view_part(const nlohmann::json& scene, const std::string& base_dir) {
    nlohmann::json j = only_parts(scene, {"camera", "render", "shadows", "shading", "xu"});
    j["hair"] = kStandInHair;
    j["lights"] = kStandInLights;
    return build_scene(j, base_dir);
}

Scene build_hair_part(const nlohmann::json& scene, const std::string& base_dir) {
    nlohmann::json j = only_parts(scene, {"hair", "head"}); // the head: the procedural scalp's, or the roots' fit
    j["lights"] = kStandInLights;
    return build_scene(j, base_dir);
}

bool lights_need_gl(const nlohmann::json& scene) {
    return scene.contains("lights") && scene["lights"].is_object() && scene["lights"].contains("count") &&
           scene["lights"]["count"].is_string();
}

Scene build_lights_part(const nlohmann::json& scene, const std::string& base_dir, const ProgressFn& progress,
                        const LightCountStep& choose_light_count) {
    nlohmann::json j = only_parts(scene, {"lights", "params"}); // params: choosing N renders with them
    j["hair"] = kStandInHair;
    return build_scene(j, base_dir, progress, choose_light_count);
}

} // namespace hairshade
