// PickingPass: the disc's bounding box scissored, drawn and read back once per four samples.
#include "render/passes/picking_pass.h"

#include <algorithm>
#include <cmath>

#include "gpu/gl_framebuffers.h"
#include "gpu/gl_readback.h"
#include "gpu/gl_textures.h"
#include "hs_bindings.glsl"

namespace hairshade {

template <class Each>
void PickingPass::read_disc(const FrameTargets& t, GLuint vertex_array, float x, float y, float radius, int channel,
                            Each each) {
    if (!t.vis_tangent || t.width < 1 || t.height < 1 || !(radius >= 0.0f)) return;
    // the disc's bounding box in GL's rows (bottom-up), clipped to the frame
    int x0 = std::max(0, int(std::floor(x - radius))), x1 = std::min(t.width - 1, int(std::ceil(x + radius)));
    int top = std::max(0, int(std::floor(y - radius))), bottom = std::min(t.height - 1, int(std::ceil(y + radius)));
    if (x0 > x1 || top > bottom) return;
    int w = x1 - x0 + 1, h = bottom - top + 1, gl_y0 = t.height - 1 - bottom;
    if (ids_width_ != t.width || ids_height_ != t.height || !ids_fbo_) {
        ids_tex_ = render_target_texture(GL_RGBA32F, t.width, t.height);
        ids_fbo_ = framebuffer_of(ids_tex_, "strand id target");
        ids_width_ = t.width, ids_height_ = t.height;
    }
    GlProgram& p = program_.get();
    p.use();
    p.set("u_samples", t.samples);
    p.set("u_channel", channel);
    glBindFramebuffer(GL_FRAMEBUFFER, ids_fbo_.get());
    glViewport(0, 0, t.width, t.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, gl_y0, w, h);
    glBindVertexArray(vertex_array);
    glActiveTexture(GL_TEXTURE0 + HS_UNIT_VISIBILITY_TANGENT);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.vis_tangent.get());
    glActiveTexture(GL_TEXTURE0 + HS_UNIT_VISIBILITY_POSITION);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.vis_position.get());
    for (int first = 0; first < t.samples; first += 4) {
        p.set("u_first_sample", first);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        std::vector<float> rgba = read_rgba_floats(x0, gl_y0, w, h);
        for (int row = 0; row < h; ++row)
            for (int col = 0; col < w; ++col) {
                float px = float(x0 + col) + 0.5f,
                      py = float(bottom - row) + 0.5f; // row 0 of the read is the bottom one
                float d2 = (px - x) * (px - x) + (py - y) * (py - y);
                if (d2 > radius * radius) continue;
                for (int c = 0; c < 4 && first + c < t.samples; ++c)
                    each(rgba[(size_t(row) * w + col) * 4 + c], size_t(row) * w + col, first + c, std::sqrt(d2));
            }
    }
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<uint32_t> PickingPass::strands_in_disc(const FrameTargets& t, GLuint vertex_array, float x, float y,
                                                   float radius) {
    std::vector<uint32_t> ids;
    read_disc(t, vertex_array, x, y, radius, 0, [&](float id, size_t, int, float) {
        if (id >= 0.0f) ids.push_back(uint32_t(id));
    });
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

std::vector<PickedSample> PickingPass::samples_in_disc(const FrameTargets& t, GLuint vertex_array, float x, float y,
                                                       float radius) {
    // two reads of the same box in the same order: the ids, then the points along the strands
    std::vector<PickedSample> samples;
    std::vector<float> ids;
    read_disc(t, vertex_array, x, y, radius, 0, [&](float id, size_t, int, float d) {
        ids.push_back(id);
        PickedSample s;
        s.distance_px = d;
        samples.push_back(s);
    });
    size_t k = 0;
    read_disc(t, vertex_array, x, y, radius, 1, [&](float point, size_t, int, float) {
        if (k < samples.size()) samples[k].point = point;
        ++k;
    });
    std::vector<PickedSample> out;
    for (size_t i = 0; i < samples.size(); ++i)
        if (ids[i] >= 0.0f) {
            samples[i].strand = uint32_t(ids[i]);
            out.push_back(samples[i]);
        }
    return out;
}

} // namespace hairshade
