// ForwardShadingPass: depth pre-pass, shading with GL_EQUAL after it (GL_LESS without), MSAA resolve.
#include "render/passes/forward_shading_pass.h"

namespace hairshade {

void ForwardShadingPass::run(FrameContext& f, const FrameTargets& targets, const GpuScene& scene) {
    const RenderSettings& s = f.settings;
    glEnable(GL_DEPTH_TEST);
    prepass_timer.begin(f.timed);
    if (s.depth_prepass) {
        glDepthFunc(GL_LESS);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        GlProgram& d = depth_only_.get();
        d.use();
        f.set_view_uniforms(d);
        f.draw_ribbons();
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    prepass_timer.end();
    f.stats.prepass_wall_ms = f.wall_mark();

    glDepthFunc(s.depth_prepass ? GL_EQUAL : GL_LESS);
    glDepthMask(s.depth_prepass ? GL_FALSE : GL_TRUE);
    GlProgram& shade =
        programs_.get(s.method, s.quadrature_intervals, scene.table_needs_xu(), s.multiple_scattering, s.xu_variant);
    shade.use();
    f.set_view_uniforms(shade);
    set_method_uniforms(shade, f, scene);
    slices.run(shade, f, scene, 1, [&](int) { f.draw_ribbons(); });
    glDepthMask(GL_TRUE);
    f.stats.shading_wall_ms = f.wall_mark();

    resolve_timer.begin(f.timed);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, targets.msaa_fbo.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, targets.linear_fbo.get());
    glBlitFramebuffer(0, 0, s.width, s.height, 0, 0, s.width, s.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    resolve_timer.end();
    f.stats.resolve_wall_ms = f.wall_mark();
}

} // namespace hairshade
