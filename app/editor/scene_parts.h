// One part of a scene (its hair, its lights, its camera and settings) built from the scene JSON by the
// engine's build_scene, with one-strand and one-light stand-ins for the parts not asked for.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace hairshade {

// camera, render, shadows, shading and xu (the camera framed on the stand-in hair: reframe on the real one).
Scene build_view_part(const nlohmann::json& scene, const std::string& base_dir);
// hair: generated or read (InputError for a bad file or spec).
Scene build_hair_part(const nlohmann::json& scene, const std::string& base_dir);
// lights (and the environment map they were fitted to): CPU only, safe off the GL thread, unless
// lights.count is "auto" (choosing N renders: GL thread only; see lights_need_gl).
Scene build_lights_part(const nlohmann::json& scene, const std::string& base_dir, const ProgressFn& progress = {},
                        const LightCountStep& choose_light_count = {});
bool lights_need_gl(const nlohmann::json& scene);

// The named parts of the scene (those it has), nothing else.
nlohmann::json only_parts(const nlohmann::json& scene, std::initializer_list<const char*> parts);

} // namespace hairshade
