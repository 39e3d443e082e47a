// Deferred shading pass (fullscreen.vert + hair_deferred.frag, xu or reference): one fragment a pixel shades
// the front strands of its samples from the visibility target into the linear image, with the background.
#pragma once
#include "render/frame_context.h"
#include "render/frame_targets.h"
#include "render/gpu_scene.h"
#include "render/passes/shading_methods.h"

namespace hairshade {

class DeferredShadingPass {
public:
    void run(FrameContext& f, const FrameTargets& targets, const GpuScene& scene);
    ShadingSlices slices; // stats.shading_ms

private:
    MethodPrograms programs_{"fullscreen.vert", "hair_deferred.frag"};
};

} // namespace hairshade
