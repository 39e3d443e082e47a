// ConvolutionTableTexture: the convolution table built on the GPU (or the CPU) and uploaded as one RGB
// 3D texture in engine/approx/convolution_table.h's layout.
#include "render/convolution_table_texture.h"

#include <chrono>

#include "approx/xu.h"
#include "gpu/gl_framebuffers.h"
#include "gpu/gl_textures.h"
#include "hs_bindings.glsl"

namespace hairshade {

namespace {

bool same_table_params(FiberParams a, const FiberParams& b) {
    a.eccentricity = b.eccentricity; // eccentric fibres are shaded by xu, not from the table
    return same_params(a, b);
}

// The GL state the build changes, put back when it ends.
struct SavedState {
    GLint draw_fb = 0, read_fb = 0, program = 0, viewport[4] = {0, 0, 0, 0}, scissor_box[4] = {0, 0, 0, 0};
    GLboolean blend = GL_FALSE, scissor = GL_FALSE, depth = GL_FALSE;
    SavedState() {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fb);
        glGetIntegerv(GL_CURRENT_PROGRAM, &program);
        glGetIntegerv(GL_VIEWPORT, viewport);
        glGetIntegerv(GL_SCISSOR_BOX, scissor_box);
        blend = glIsEnabled(GL_BLEND), scissor = glIsEnabled(GL_SCISSOR_TEST), depth = glIsEnabled(GL_DEPTH_TEST);
    }
    ~SavedState() {
        // what was bound may have been deleted meanwhile (a program deleted while in use lives until it is
        // unbound): 0 then
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw_fb && glIsFramebuffer(GLuint(draw_fb)) ? GLuint(draw_fb) : 0);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fb && glIsFramebuffer(GLuint(read_fb)) ? GLuint(read_fb) : 0);
        glUseProgram(program && glIsProgram(GLuint(program)) ? GLuint(program) : 0);
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        glScissor(scissor_box[0], scissor_box[1], scissor_box[2], scissor_box[3]);
        (blend ? glEnable : glDisable)(GL_BLEND);
        (scissor ? glEnable : glDisable)(GL_SCISSOR_TEST);
        (depth ? glEnable : glDisable)(GL_DEPTH_TEST);
    }
};

} // namespace

void ConvolutionTableTexture::restart() const { stale_ = true, rows_done_ = 0, lobes_done_ = 0, parts_ms_ = 0.0; }

void ConvolutionTableTexture::set_params(const FiberParams& p) {
    if (!same_table_params(p, params_)) restart();
    params_ = p;
}

void ConvolutionTableTexture::set_build(TableBuild b) {
    if (b != build_) restart();
    build_ = b;
}

int ConvolutionTableTexture::build_rows_total() {
    const ConvolutionTableSize s = shader_convolution_table_size();
    return s.d * s.nodes;
}

void ConvolutionTableTexture::draw_rows(const ShadingTextures& xu_tables, const FibreBlock& fibre, int row_begin,
                                        int row_end) const {
    const ConvolutionTableSize s = shader_convolution_table_size();
    const int width = s.h * s.phi, height = s.d * s.nodes;
    SavedState saved;
    if (!build_fb_) {
        for (GlTexture& t : lobes_) t = render_target_texture(GL_RGBA32F, width, height);
        build_fb_ = make_framebuffer({{GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, lobes_[0].get()},
                                      {GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, lobes_[1].get()},
                                      {GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, lobes_[2].get()}},
                                     "convolution table's build target");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, build_fb_.get());
    const bool improved = variant_ == XuVariant::Improved;
    std::unique_ptr<GlProgram>& program = program_[improved ? 1 : 0];
    if (!program)
        program = std::make_unique<GlProgram>(
            "fullscreen.vert", "conv_table_build.frag",
            std::vector<std::string>{improved ? std::string("HS_XU_IMPROVED")
                                              : "HS_XU_M " + std::to_string(kConvolutionTableIntervals)});
    const struct {
        int unit;
        GLenum target;
        GLuint texture;
    } units[] = {{HS_UNIT_TABLE_C, GL_TEXTURE_2D_ARRAY, xu_tables.table_C.get()},
                 {HS_UNIT_TABLE_K_TT, GL_TEXTURE_2D, xu_tables.table_K_TT.get()},
                 {HS_UNIT_TABLE_K_TRT, GL_TEXTURE_2D, xu_tables.table_K_TRT.get()},
                 {HS_UNIT_TABLE_C4, GL_TEXTURE_2D_ARRAY, xu_tables.table_C4.get()},
                 {HS_UNIT_XU_FIT_TT, GL_TEXTURE_2D, fibre.fit_tt()},
                 {HS_UNIT_XU_FIT_TRT, GL_TEXTURE_2D_ARRAY, fibre.fit_trt()},
                 {HS_UNIT_TABLE_R_FIT, GL_TEXTURE_2D_ARRAY, xu_tables.table_R_fit.get()},
                 {HS_UNIT_XU_FIT_TT_IMPROVED, GL_TEXTURE_2D, fibre.fit_tt_improved()},
                 {HS_UNIT_XU_FIT_TRT_IMPROVED, GL_TEXTURE_2D_ARRAY, fibre.fit_trt_improved()}};
    for (const auto& u : units) {
        glActiveTexture(GLenum(GL_TEXTURE0 + u.unit));
        glBindTexture(u.target, u.texture);
    }
    glBindBufferBase(GL_UNIFORM_BUFFER, HS_BINDING_FIBER, fibre.buffer());
    program->use();
    program->set("u_quadrature_intervals", kConvolutionTableIntervals);
    // xu's light-independent fits (glsl/hs_xu_fits.glsl), as the shading pass sets them
    program->set("u_xu_fit_axes", fibre.fit_axes());
    const std::vector<glm::vec2>& split = fibre.fit_split();
    for (size_t l = 0; l < split.size(); ++l)
        program->set(("u_xu_fit_split[" + std::to_string(l) + "]").c_str(), split[l]);
    glViewport(0, 0, width, height);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, row_begin, width, row_end - row_begin);
    if (!empty_vao_) empty_vao_ = GlVertexArray(gl_create_vertex_array());
    GLint vao = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
    glBindVertexArray(empty_vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(GLuint(vao));
}

void ConvolutionTableTexture::upload_lobe(int lobe) const {
    const ConvolutionTableSize s = shader_convolution_table_size();
    const int width = s.h * s.phi, height = s.d * s.nodes;
    SavedState saved;
    // at the first lobe the storage, its texels to come (the layout: x fastest, then y, then z = block x phi + k)
    if (lobe == 0) pending_ = texture_3d(GL_RGB32F, {s.h, s.d, s.phi * s.nodes * 3}, {GL_RGB, GL_FLOAT, nullptr});
    std::vector<float> rgba(size_t(width) * size_t(height) * 4), texels(size_t(s.h) * size_t(s.d) * size_t(s.phi) * 3);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, build_fb_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + lobe));
    glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    glBindTexture(GL_TEXTURE_3D, pending_.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int node = 0; node < s.nodes; ++node) { // block node x 3 + lobe: phi slices, contiguous in z
        for (int k = 0; k < s.phi; ++k)
            for (int j = 0; j < s.d; ++j)
                for (int i = 0; i < s.h; ++i) {
                    size_t from = (size_t(node * s.d + j) * size_t(width) + size_t(k * s.h + i)) * 4;
                    size_t to = (size_t(k) * size_t(s.d) + size_t(j)) * size_t(s.h) + size_t(i);
                    for (int c = 0; c < 3; ++c) texels[3 * to + size_t(c)] = rgba[from + size_t(c)];
                }
        glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, (node * 3 + lobe) * s.phi, s.h, s.d, s.phi, GL_RGB, GL_FLOAT,
                        texels.data());
    }
}

void ConvolutionTableTexture::upload(const std::vector<float>& texels) const {
    const ConvolutionTableSize s = shader_convolution_table_size();
    built(texture_3d(GL_RGB32F, {s.h, s.d, s.phi * s.nodes * 3}, {GL_RGB, GL_FLOAT, texels.data()}));
}

void ConvolutionTableTexture::built(GlTexture table) const {
    texture_ = std::move(table);
    stale_ = false;
    rows_done_ = 0;
    lobes_done_ = 0;
    ++builds_;
}

bool ConvolutionTableTexture::build_some(const ShadingTextures& xu_tables, const FibreBlock& fibre, XuVariant variant,
                                         int rows) const {
    if (variant != variant_) variant_ = variant, restart();
    if (!stale(variant)) return true;
    auto t0 = std::chrono::steady_clock::now();
    if (build_ == TableBuild::Cpu) {
        upload(build_convolution_table(params_, table_source_of(variant_), shader_convolution_table_size(),
                                       kConvolutionTableIntervals)
                   .texels);
    } else {
        const int total = build_rows_total();
        if (rows_done_ == 0) parts_ms_ = 0.0;
        if (rows_done_ < total) {
            int end = std::min(total, rows_done_ + std::max(1, rows));
            draw_rows(xu_tables, fibre, rows_done_, end);
            rows_done_ = end;
        } else {
            upload_lobe(lobes_done_++);
            if (lobes_done_ == 3) built(std::move(pending_));
        }
        glFinish(); // the part's time is spent now, not in the next draw
    }
    parts_ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!stale_) build_ms_ = parts_ms_, parts_ms_ = 0.0;
    return !stale_;
}

void ConvolutionTableTexture::ensure_built(const ShadingTextures& xu_tables, const FibreBlock& fibre,
                                           XuVariant variant) const {
    while (!build_some(xu_tables, fibre, variant, build_rows_total())) {}
}

} // namespace hairshade
