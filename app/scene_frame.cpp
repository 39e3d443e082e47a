// A built scene's GL frame: the steps `hairshade render` and the Python module's Renderer take alike.
#include "scene_frame.h"

#include "scene/scene_upload.h"

namespace hairshade {

FrameStats render_scene_frame(HairRenderer& renderer, SelfShadowing& shadowing, const Scene& scene,
                              const ProgressFn& shadow_progress, const ProgressFn& render_progress) {
    upload_scene(renderer, scene);
    if (scene.shadows.enabled) {
        shadowing.update(scene.hair, scene.lights, scene.shadows, shadow_progress, &scene.head);
        renderer.set_shadowing(&shadowing.volume(), &shadowing.grid(), scene.shadows.extinction);
    } else {
        renderer.set_shadowing(nullptr, nullptr, 0.0f);
    }
    return renderer.render(scene.camera, scene.render, render_progress);
}

} // namespace hairshade
