// Scene files (JSON): the hair, the lights, the scattering parameters, the camera and the render
// settings, with `key=value` overrides; every key checked, every problem named.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hair/head_mesh.h"
#include "hair/procedural.h"
#include "fit/light_count.h"
#include "image/env_map.h"
#include "progress.h"
#include "render/camera.h"
#include "srbf/srbf_lights.h"
#include "render/render_settings.h"
#include "render/self_shadowing.h"
#include "scattering/fiber_params.h"

namespace hairshade {

struct Scene {
    StrandSet hair; // hair.point_modifiers: hair_gradient times paint
    // hair.gradient's per-point modifiers and hair.paint's (empty: none), the two layers the editor keeps apart
    std::vector<glm::vec4> hair_gradient, paint;
    std::string hair_description; // for messages and the summary line
    std::vector<SrbfLight> lights;
    std::string lights_description;
    // The environment map the lights were fitted to (lights.env), for the background and the reference;
    // null when the lights are a preset or a list (the environment is then their sum).
    std::shared_ptr<const EnvironmentMap> environment;
    std::vector<std::string> warnings; // the map's (8-bit, repaired or clamped texels)
    FiberParams params;
    Camera camera;
    bool frame_camera = true; // the camera frames the hair's bounds (no distance/eye given)
    RenderSettings render;
    ShadowOptions shadows; // render.shadows follows shadows.enabled
    // The head (head.*): the ellipsoid under a procedural scalp, one fitted to a hair file's roots, or
    // head.file's OBJ mesh; empty with head.enabled false, for the sheet, or when no ellipsoid fits the roots.
    HeadMesh head;
    std::string head_description;
};

// Reads a JSON file; InputError "cannot open <what> <path>" or "<what> <path> is not valid JSON: ...".
nlohmann::json read_json_file(const std::string& path, const char* what);

// Reads a scene file; relative paths inside it are relative to the file. InputError names the file.
nlohmann::json read_scene_file(const std::string& path);

// The bundled default scene, data/scenes/default.json ($HAIRSHADE_DATA_DIR/scenes/default.json when set).
std::string default_scene_path();

// Applies "key=value": a scattering parameter name ("eta=1.6", "sigma_a=0.3,0.5,1.2") or a dotted path
// into the scene ("render.exposure=1", "camera.yaw_deg=30", "hair.procedural.strands=500"). The value
// is read as JSON when it parses, as three numbers when it has two commas, else as a string. Throws
// InputError for a malformed pair or an unknown key.
void apply_override(nlohmann::json& scene, const std::string& assignment);

// Builds the scene (generating or reading hair, reading lights or fitting them to the environment map,
// through the fit cache). `base_dir` resolves relative paths. Building never renders: lights.count "auto"
// needs `choose_light_count` (render/choose_lights.h's light_count_by_rendering(), with a GL context
// current), and without it is an InputError that says so.
// `fit_progress` follows the fit of the lights, and while N is chosen gets a line a trial (kProgressLine).
// `hair_arrays` (the Python module's arrays) stands in for hair.file's strands when given, with the same
// hair.* keys applying (seating, radius, thickness, children, variation); the scene then names no hair.file
// or hair.procedural.
Scene build_scene(const nlohmann::json& j, const std::string& base_dir, const ProgressFn& fit_progress = {},
                  const LightCountStep& choose_light_count = {}, const StrandSet* hair_arrays = nullptr);

} // namespace hairshade
