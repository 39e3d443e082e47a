// VisibilityPass: clear to "no hair" (HS_NO_HAIR_ID), then the ribbons and the head with depth test.
#include "render/passes/visibility_pass.h"

#include "hs_bindings.glsl"

namespace hairshade {

void VisibilityPass::run(FrameContext& f, const FrameTargets& targets, const HeadBuffers& head) {
    run_part(f, targets, head, 0, f.segments);
}

void VisibilityPass::run_part(FrameContext& f, const FrameTargets& targets, const HeadBuffers& head, size_t first,
                              size_t count) {
    glBindFramebuffer(GL_FRAMEBUFFER, targets.visibility_fbo.get());
    if (first == 0) {
        const float no_hair[4] = {0.0f, 0.0f, 0.0f, float(HS_NO_HAIR_ID)}, zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        glClearBufferfv(GL_COLOR, 0, no_hair);
        glClearBufferfv(GL_COLOR, 1, zero);
        glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
        glClear(GL_DEPTH_BUFFER_BIT);
    }
    f.stats.background_wall_ms = f.wall_mark();

    timer.begin(f.timed);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    GlProgram& vis = program_.get();
    vis.use();
    f.set_view_uniforms(vis);
    f.draw_ribbons(first, count);
    bool last = f.strip || f.warming || first + count >= f.segments;
    if (!head.empty() && last) {
        GlProgram& head_vis = head_program_.get();
        head_vis.use();
        f.set_view_uniforms(head_vis);
        head.draw(f.warming);
    }
    timer.end();
    f.stats.prepass_wall_ms = f.wall_mark();
}

} // namespace hairshade
