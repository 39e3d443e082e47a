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
    PassTimer timer; // stats.prepass_ms

private:
    LazyProgram program_{"hair_ribbon.vert", "hair_visibility.frag"};
};

} // namespace hairshade
