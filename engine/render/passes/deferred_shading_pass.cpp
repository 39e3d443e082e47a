// DeferredShadingPass: the full-screen slices; the first paints the environment behind uncovered samples.
#include "render/passes/deferred_shading_pass.h"

#include <algorithm>

namespace hairshade {

namespace {

// The deferred shading's program with the frame's uniforms set, drawing into the linear image.
GlProgram& prepare(MethodPrograms& programs, FrameContext& f, const FrameTargets& targets, const GpuScene& scene) {
    glBindFramebuffer(GL_FRAMEBUFFER, targets.linear_fbo.get());
    glDisable(GL_DEPTH_TEST);
    GlProgram& shade = programs.get(f.settings.method, f.settings.quadrature_intervals, scene.table_needs_xu(),
                                    f.settings.multiple_scattering, f.settings.xu_variant);
    shade.use();
    f.set_view_uniforms(shade);
    set_method_uniforms(shade, f, scene);
    shade.set("u_samples", f.stats.samples);
    shade.set("u_max_shades", std::clamp(f.settings.max_shades, 1, f.stats.samples));
    return shade;
}

} // namespace

void DeferredShadingPass::run_step(FrameContext& f, const FrameTargets& targets, const GpuScene& scene,
                                   const ShadingSlices::Plan& plan, int first, int count, bool add,
                                   const RefinementBand& band, const std::vector<std::array<int, 4>>& rects) {
    const RenderSettings& s = f.settings;
    int rows = std::max(0, band.row_end - band.row_begin), columns = std::max(0, band.x_end - band.x_begin);
    int background = !add && s.background && s.view == RenderView::Shaded ? 1 : 0;
    bool whole = rects.size() == 1 && rects[0] == std::array<int, 4>{band.x_begin, band.row_begin, columns, rows};
    if (!add && !whole) { // the band's pixels without hair, under the rectangles as well (they are shaded next)
        glBindFramebuffer(GL_FRAMEBUFFER, targets.linear_fbo.get());
        glDisable(GL_DEPTH_TEST);
        GlProgram& empty = background_.get();
        empty.use();
        f.set_view_uniforms(empty);
        empty.set("u_samples", f.stats.samples);
        empty.set("u_background", background);
        glScissor(band.x_begin, band.row_begin, columns, rows);
        glEnable(GL_SCISSOR_TEST);
        f.draw_fullscreen(); // ends with the scissor test off
    }
    if (rects.empty()) return; // no hair in the band
    GlProgram& shade = prepare(programs_, f, targets, scene);
    ShadingSlices::set_range(shade, plan, first, count);
    shade.set("u_background", background);
    if (add) {
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE);
    }
    for (const std::array<int, 4>& r : rects) {
        glScissor(r[0], r[1], r[2], r[3]);
        glEnable(GL_SCISSOR_TEST);
        f.draw_fullscreen(); // ends with the scissor test off
    }
    glDisable(GL_BLEND);
}

void DeferredShadingPass::run(FrameContext& f, const FrameTargets& targets, const GpuScene& scene) {
    const RenderSettings& s = f.settings;
    GlProgram& shade = prepare(programs_, f, targets, scene);
    int shades = std::clamp(s.max_shades, 1, f.stats.samples);
    slices.run(shade, f, scene, shades, [&](int slice) {
        shade.set("u_background", slice == 0 && s.background && s.view == RenderView::Shaded ? 1 : 0);
        f.draw_fullscreen();
    });
    f.stats.shading_wall_ms = f.wall_mark();
}

} // namespace hairshade
