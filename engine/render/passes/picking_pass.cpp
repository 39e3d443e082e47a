// PickingPass: the disc's bounding box scissored, drawn and read back once per four samples.
#include "render/passes/picking_pass.h"

#include <algorithm>
#include <cmath>

#include "gpu/gl_framebuffers.h"
#include "gpu/gl_readback.h"
#include "gpu/gl_textures.h"
#include "hs_bindings.glsl"

namespace hairshade {

std::vector<uint32_t> PickingPass::strands_in_disc(const FrameTargets& t, GLuint vertex_array, float x, float y,
                                                   float radius) {
    std::vector<uint32_t> ids;
    if (!t.vis_tangent || t.width < 1 || t.height < 1 || !(radius >= 0.0f)) return ids;
    // the disc's bounding box in GL's rows (bottom-up), clipped to the frame
    int x0 = std::max(0, int(std::floor(x - radius))), x1 = std::min(t.width - 1, int(std::ceil(x + radius)));
    int top = std::max(0, int(std::floor(y - radius))), bottom = std::min(t.height - 1, int(std::ceil(y + radius)));
    if (x0 > x1 || top > bottom) return ids;
    int w = x1 - x0 + 1, h = bottom - top + 1, gl_y0 = t.height - 1 - bottom;
    if (ids_width_ != t.width || ids_height_ != t.height || !ids_fbo_) {
        ids_tex_ = render_target_texture(GL_RGBA32F, t.width, t.height);
        ids_fbo_ = framebuffer_of(ids_tex_, "strand id target");
        ids_width_ = t.width, ids_height_ = t.height;
    }
    GlProgram& p = program_.get();
    p.use();
    p.set("u_samples", t.samples);
    glBindFramebuffer(GL_FRAMEBUFFER, ids_fbo_.get());
    glViewport(0, 0, t.width, t.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, gl_y0, w, h);
    glBindVertexArray(vertex_array);
    glActiveTexture(GL_TEXTURE0 + HS_UNIT_VISIBILITY_TANGENT);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.vis_tangent.get());
    for (int first = 0; first < t.samples; first += 4) {
        p.set("u_first_sample", first);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        std::vector<float> rgba = read_rgba_floats(x0, gl_y0, w, h);
        for (int row = 0; row < h; ++row)
            for (int col = 0; col < w; ++col) {
                float px = float(x0 + col) + 0.5f,
                      py = float(bottom - row) + 0.5f; // row 0 of the read is the bottom one
                if ((px - x) * (px - x) + (py - y) * (py - y) > radius * radius) continue;
                for (int c = 0; c < 4 && first + c < t.samples; ++c) {
                    float id = rgba[(size_t(row) * w + col) * 4 + c];
                    if (id >= 0.0f) ids.push_back(uint32_t(id));
                }
            }
    }
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

} // namespace hairshade
