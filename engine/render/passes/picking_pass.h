// Picking pass (fullscreen.vert + strand_ids.frag): the strand ids of the last deferred frame's visibility
// target under a disc, four samples a pixel at a time (HairRenderer::strands_in_disc).
#pragma once
#include <cstdint>
#include <vector>

#include "gpu/lazy_program.h"
#include "render/frame_targets.h"

namespace hairshade {

class PickingPass {
public:
    // The strands in front at any sample of the pixels whose centres lie within `radius` of (x, y) (x right,
    // y down from the top-left corner), sorted, each once. `vertex_array`: any (the draw reads no attributes).
    std::vector<uint32_t> strands_in_disc(const FrameTargets& targets, GLuint vertex_array, float x, float y,
                                          float radius);

private:
    LazyProgram program_{"fullscreen.vert", "strand_ids.frag"};
    GlTexture ids_tex_; // RGBA32F: four samples' ids a pixel
    GlFramebuffer ids_fbo_;
    int ids_width_ = 0, ids_height_ = 0;
};

} // namespace hairshade
