// A built scene's GL frame, shared by `hairshade render` and the Python module: upload, self-shadowing, render.
#pragma once
#include "progress.h"
#include "render/hair_renderer.h"
#include "render/self_shadowing.h"
#include "scene/scene.h"

namespace hairshade {

// Uploads `scene` to `renderer` (which may have rendered another scene before), builds its self-shadowing
// into `shadowing` when shadows.enabled (else the renderer's shadowing is cleared) and renders the frame.
// `shadow_progress` follows the self-shadowing, `render_progress` the reference's shading passes.
// Needs the renderer's GL context current.
// build_scene (with lights.count "auto" by rendering), then, when render.error_budget > 0, the cheapest
// configuration within it (scene/error_budget.h): its scene keys applied to `j` and the scene built again.
// The choice is cached in the fit cache's folder, keyed by the scene's JSON (a second render probes nothing).
// `summary` gets the choice's line (empty when the scene names no budget). Needs a current GL 4.3 context.
Scene build_scene_within_budget(nlohmann::json& j, const std::string& base_dir, const ProgressFn& fit_progress,
                                const ProgressFn& budget_progress, std::string* summary,
                                const StrandSet* hair_arrays = nullptr);

FrameStats render_scene_frame(HairRenderer& renderer, SelfShadowing& shadowing, const Scene& scene,
                              const ProgressFn& shadow_progress = {}, const ProgressFn& render_progress = {});

} // namespace hairshade
