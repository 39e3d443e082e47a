// Visibility pass (hair_ribbon.vert + hair_visibility.frag): the deferred path's depth pre-pass, keeping
// each MSAA sample's front strand (tangent, strand, position) in the visibility target.
#pragma once
#include "gpu/lazy_program.h"
#include "gpu/pass_timer.h"
#include "render/frame_context.h"
#include "render/frame_targets.h"

namespace hairshade {

class VisibilityPass {
public:
    void run(FrameContext& f, const FrameTargets& targets);
    // The pass in parts (the editor after a camera edit): segments [first, first + count) of f's, the
    // target cleared before the first part. The parts in order give run()'s target bit for bit.
    void run_part(FrameContext& f, const FrameTargets& targets, size_t first, size_t count);
    PassTimer timer; // stats.prepass_ms

private:
    LazyProgram program_{"hair_ribbon.vert", "hair_visibility.frag"};
};

} // namespace hairshade
