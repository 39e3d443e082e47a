// Deferred shading pass (fullscreen.vert + hair_deferred.frag, xu or reference): one fragment a pixel shades
// the front strands of its samples from the visibility target into the linear image, with the background.
#pragma once
#include <array>
#include <vector>

#include "render/frame_context.h"
#include "render/frame_targets.h"
#include "render/gpu_scene.h"
#include "render/passes/shading_methods.h"
#include "render/refinement_band.h"

namespace hairshade {

class DeferredShadingPass {
public:
    void run(FrameContext& f, const FrameTargets& targets, const GpuScene& scene);
    // One step of a progressive frame (HairRenderer::refine): the items [first, first + count) of `plan`
    // within the band's rows and columns of the image (bottom row 0), written (with the background) when
    // `add` is false, else added. Steps over a tile's items in order sum to run()'s image. Only the
    // rectangles {x, y, width, height} within the band are shaded: the caller vouches that the band's other
    // pixels have no hair in any sample, and they get what the shading gives them there
    // (deferred_background.frag when written; nothing when added).
    void run_step(FrameContext& f, const FrameTargets& targets, const GpuScene& scene, const ShadingSlices::Plan& plan,
                  int first, int count, bool add, const RefinementBand& band,
                  const std::vector<std::array<int, 4>>& rects);
    ShadingSlices slices; // stats.shading_ms

private:
    MethodPrograms programs_{"fullscreen.vert", "hair_deferred.frag"};
    LazyProgram background_{"fullscreen.vert", "deferred_background.frag"};
};

} // namespace hairshade
