// Visibility pass (hair_ribbon.vert + hair_visibility.frag): the deferred path's depth pre-pass, keeping
// each MSAA sample's front strand (tangent, strand, position) in the visibility target, or the head's
// (head.vert + head_visibility.frag: normal, HS_HEAD_ID, position) where the head is in front.
#pragma once
#include "gpu/lazy_program.h"
#include "gpu/pass_timer.h"
#include "render/frame_context.h"
#include "render/frame_targets.h"
#include "render/head_buffers.h"

namespace hairshade {

class VisibilityPass {
public:
    // The ribbons, then the head (opaque, depth-tested with them) when there is one.
    void run(FrameContext& f, const FrameTargets& targets, const HeadBuffers& head);
    // The pass in parts (the editor after a camera edit): segments [first, first + count) of f's, the
    // target cleared before the first part, the head drawn after the last. The parts in order give run()'s
    // target bit for bit.
    void run_part(FrameContext& f, const FrameTargets& targets, const HeadBuffers& head, size_t first, size_t count);
    PassTimer timer; // stats.prepass_ms

private:
    LazyProgram program_{"hair_ribbon.vert", "hair_visibility.frag"};
    LazyProgram head_program_{"head.vert", "head_visibility.frag"};
};

} // namespace hairshade
