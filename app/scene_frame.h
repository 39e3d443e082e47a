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
FrameStats render_scene_frame(HairRenderer& renderer, SelfShadowing& shadowing, const Scene& scene,
                              const ProgressFn& shadow_progress = {}, const ProgressFn& render_progress = {});

} // namespace hairshade
