// Background pass (fullscreen.vert + background.frag): the forward path's MSAA colour target cleared, and
// the environment drawn behind the hair when settings.background (the deferred shading paints its own).
#pragma once
#include "gpu/lazy_program.h"
#include "gpu/pass_timer.h"
#include "render/frame_context.h"
#include "render/frame_targets.h"

namespace hairshade {

class BackgroundPass {
public:
    void run(FrameContext& f, const FrameTargets& targets);
    PassTimer timer; // stats.background_ms

private:
    LazyProgram program_{"fullscreen.vert", "background.frag"};
};

} // namespace hairshade
