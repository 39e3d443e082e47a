// A scene path traced (render.method "pathtrace"), shared by `hairshade render` and the Python module.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "image/image.h"
#include "pathtrace/path_tracer.h"
#include "progress.h"
#include "scene/scene.h"

namespace hairshade {

// True when the scene asks for the path tracer (render.method "pathtrace").
bool wants_pathtrace(const nlohmann::json& scene);

struct PathTraceFrame {
    Scene scene;
    PathTraceSettings settings; // as run: `pt` with the scene's size, occlusion, background and lobe gains
    PathTraceResult result;     // result.image: linear RGB
    Image display;              // result.image display-encoded by the scene's exposure and tone curve
    std::string light_text;     // what lit it, for the summary
};

// Builds `scene` (its render.method is removed: the path tracer runs without the GL renderer; lights.env is
// fitted with one SRBF only, as the map itself is the light) with relative paths from `base_dir`, and path
// traces it with `pt`'s samples, depth, seed, threads and filter. `hair_arrays` as build_scene takes it.
// Throws InputError for bad input.
PathTraceFrame path_trace_scene(nlohmann::json scene, const std::string& base_dir, PathTraceSettings pt,
                                const ProgressFn& fit_progress = {}, const ProgressFn& progress = {},
                                const StrandSet* hair_arrays = nullptr);

} // namespace hairshade
