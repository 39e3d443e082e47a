// DisplayPass: one full-screen triangle into the display target, then the frame's end (glFinish).
#include "render/passes/display_pass.h"

namespace hairshade {

void DisplayPass::run(FrameContext& f, const FrameTargets& targets) {
    const RenderSettings& s = f.settings;
    timer.begin(f.timed);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.display_fbo.get());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    GlProgram& d = program_.get();
    d.use();
    // the transmittance view shows its values as they are, clamped to [0, 1]
    d.set("u_exposure", s.view == RenderView::Transmittance ? 0.0f : s.exposure);
    d.set("u_tone_curve", int(s.view == RenderView::Transmittance ? ToneCurve::Clamp : s.tone_curve));
    f.draw_fullscreen();
    timer.end();
    glFinish();
    f.stats.resolve_wall_ms += f.wall_mark();
}

} // namespace hairshade
