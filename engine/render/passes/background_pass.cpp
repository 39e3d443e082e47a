// BackgroundPass: clear to black at depth 1, then each pixel's view ray in the environment map.
#include "render/passes/background_pass.h"

namespace hairshade {

void BackgroundPass::run(FrameContext& f, const FrameTargets& targets) {
    glBindFramebuffer(GL_FRAMEBUFFER, targets.msaa_fbo.get());
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    timer.begin(f.timed);
    if (f.settings.background) {
        glDisable(GL_DEPTH_TEST);
        GlProgram& b = program_.get();
        b.use();
        f.set_view_uniforms(b);
        f.draw_fullscreen();
    }
    timer.end();
    f.stats.background_wall_ms = f.wall_mark();
}

} // namespace hairshade
