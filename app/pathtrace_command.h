// `hairshade render --method pathtrace`: the CPU path tracer's run of a scene (the ground truth).
#pragma once
#include <nlohmann/json.hpp>

#include "pathtrace_scene.h"
#include "render_command.h"

namespace hairshade {

// Renders `scene` (render.method "pathtrace") with o's path-tracer options to o.out. Throws InputError
// for bad input (before writing anything).
int run_pathtrace(const RenderOptions& o, nlohmann::json scene);

} // namespace hairshade
