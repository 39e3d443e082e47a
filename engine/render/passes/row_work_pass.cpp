// RowWorkPass: a pixel's shades drawn into an R32F target, read back once and summed row by row.
#include "render/passes/row_work_pass.h"

#include "gpu/gl_framebuffers.h"
#include "gpu/gl_textures.h"
#include "hs_bindings.glsl"

namespace hairshade {

std::vector<uint32_t> RowWorkPass::shades_per_row(const FrameTargets& t, GLuint vertex_array, int max_shades) {
    std::vector<uint32_t> rows;
    if (!t.vis_tangent || t.width < 1 || t.height < 1) return rows;
    if (width_ != t.width || height_ != t.height || !shades_fbo_) {
        shades_tex_ = render_target_texture(GL_R32F, t.width, t.height);
        shades_fbo_ = framebuffer_of(shades_tex_, "row work target");
        width_ = t.width, height_ = t.height;
    }
    GlProgram& p = program_.get();
    p.use();
    p.set("u_samples", t.samples);
    p.set("u_max_shades", max_shades);
    glBindFramebuffer(GL_FRAMEBUFFER, shades_fbo_.get());
    glViewport(0, 0, t.width, t.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(vertex_array);
    glActiveTexture(GL_TEXTURE0 + HS_UNIT_VISIBILITY_TANGENT);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.vis_tangent.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<float> shades(size_t(t.width) * size_t(t.height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, t.width, t.height, GL_RED, GL_FLOAT, shades.data());
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    rows.assign(size_t(t.height), 0u);
    for (int y = 0; y < t.height; ++y) // GL's rows, bottom-up as the read gives them
        for (int x = 0; x < t.width; ++x) rows[size_t(y)] += uint32_t(shades[size_t(y) * size_t(t.width) + size_t(x)]);
    return rows;
}

} // namespace hairshade
