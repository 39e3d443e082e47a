// Row-work pass (fullscreen.vert + row_work.frag): the shades per image row of the last deferred frame's visibility target, what a progressive step over a band of rows costs.
#pragma once
#include <cstdint>
#include <vector>

#include "gpu/lazy_program.h"
#include "render/frame_targets.h"

namespace hairshade {

class RowWorkPass {
public:
    // Per row, bottom row first (GL's rows, as glScissor and the refinement's bands count them): the sum over its pixels of the distinct front strands the deferred pass
    // shades (at most max_shades a pixel). `vertex_array`: any (the draw reads no attributes).
    std::vector<uint32_t> shades_per_row(const FrameTargets& targets, GLuint vertex_array, int max_shades);

private:
    LazyProgram program_{"fullscreen.vert", "row_work.frag"};
    GlTexture shades_tex_; // R32F: a pixel's shades
    GlFramebuffer shades_fbo_;
    int width_ = 0, height_ = 0;
};

} // namespace hairshade
