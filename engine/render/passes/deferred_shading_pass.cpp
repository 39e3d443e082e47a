// DeferredShadingPass: the full-screen slices; the first paints the environment behind uncovered samples.
#include "render/passes/deferred_shading_pass.h"

#include <algorithm>

namespace hairshade {

void DeferredShadingPass::run(FrameContext& f, const FrameTargets& targets, const GpuScene& scene) {
    const RenderSettings& s = f.settings;
    glBindFramebuffer(GL_FRAMEBUFFER, targets.linear_fbo.get());
    glDisable(GL_DEPTH_TEST);
    GlProgram& shade = programs_.get(s.method, scene.table_needs_xu());
    shade.use();
    f.set_view_uniforms(shade);
    set_method_uniforms(shade, f, scene);
    int shades = std::clamp(s.max_shades, 1, f.stats.samples);
    shade.set("u_samples", f.stats.samples);
    shade.set("u_max_shades", shades);
    slices.run(shade, f, scene, shades, [&](int slice) {
        shade.set("u_background", slice == 0 && s.background && s.view == RenderView::Shaded ? 1 : 0);
        f.draw_fullscreen();
    });
    f.stats.shading_wall_ms = f.wall_mark();
}

} // namespace hairshade
