// Picking pass (fullscreen.vert + strand_ids.frag): the strand ids of the last deferred frame's visibility
// target under a disc, four samples a pixel at a time (HairRenderer::strands_in_disc).
#pragma once
#include <cstdint>
#include <vector>

#include "gpu/lazy_program.h"
#include "render/frame_targets.h"
#include "render/picked_sample.h"

namespace hairshade {

class PickingPass {
public:
    // The strands in front at any sample of the pixels whose centres lie within `radius` of (x, y) (x right,
    // y down from the top-left corner), sorted, each once. `vertex_array`: any (the draw reads no attributes).
    std::vector<uint32_t> strands_in_disc(const FrameTargets& targets, GLuint vertex_array, float x, float y,
                                          float radius);
    // Every front-most sample there, with where along its strand it lies (the visibility's position w).
    std::vector<PickedSample> samples_in_disc(const FrameTargets& targets, GLuint vertex_array, float x, float y,
                                              float radius);

private:
    // Reads channel 0 (the strand ids) or 1 (the points along them) of the samples in the disc's box:
    // calls `each(strand_or_point, sample, pixel distance)` for every sample within the disc, in one order.
    template <class Each>
    void read_disc(const FrameTargets& t, GLuint vertex_array, float x, float y, float radius, int channel, Each each);
    LazyProgram program_{"fullscreen.vert", "strand_ids.frag"};
    GlTexture ids_tex_; // RGBA32F: four samples' ids a pixel
    GlFramebuffer ids_fbo_;
    int ids_width_ = 0, ids_height_ = 0;
};

} // namespace hairshade
