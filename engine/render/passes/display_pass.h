// Display pass (fullscreen.vert + display.frag): the linear image to 8-bit display RGB through exposure
// and the tone curve; the transmittance view as it is, clamped.
#pragma once
#include "gpu/lazy_program.h"
#include "gpu/pass_timer.h"
#include "render/frame_context.h"
#include "render/frame_targets.h"

namespace hairshade {

class DisplayPass {
public:
    void run(FrameContext& f, const FrameTargets& targets);
    PassTimer timer; // part of stats.resolve_ms

private:
    LazyProgram program_{"fullscreen.vert", "display.frag"};
};

} // namespace hairshade
