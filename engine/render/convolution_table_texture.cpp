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
    GLint draw_fb = 0, read_fb = 0, program = 0, viewport[4] = {0, 0, 0, 0};
    GLboolean blend = GL_FALSE, scissor = GL_FALSE, depth = GL_FALSE;
    SavedState() {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fb);
        glGetIntegerv(GL_CURRENT_PROGRAM, &program);
        glGetIntegerv(GL_VIEWPORT, viewport);
        blend = glIsEnabled(GL_BLEND), scissor = glIsEnabled(GL_SCISSOR_TEST), depth = glIsEnabled(GL_DEPTH_TEST);
    }
    ~SavedState() {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw_fb));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read_fb));
        glUseProgram(GLuint(program));
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        (blend ? glEnable : glDisable)(GL_BLEND);
        (scissor ? glEnable : glDisable)(GL_SCISSOR_TEST);
        (depth ? glEnable : glDisable)(GL_DEPTH_TEST);
    }
};

} // namespace

void ConvolutionTableTexture::set_params(const FiberParams& p) {
    if (!same_table_params(p, params_)) stale_ = true;
    params_ = p;
}

void ConvolutionTableTexture::set_build(TableBuild b) {
    if (b != build_) stale_ = true;
    build_ = b;
}

std::vector<float> ConvolutionTableTexture::build_on_gpu(const ShadingTextures& xu_tables,
                                                         const FibreBlock& fibre) const {
    const ConvolutionTableSize s = shader_convolution_table_size();
    const int width = s.h * s.phi, height = s.d * s.nodes;
    SavedState saved;
    GlTexture lobes[3] = {render_target_texture(GL_RGBA32F, width, height),
                          render_target_texture(GL_RGBA32F, width, height),
                          render_target_texture(GL_RGBA32F, width, height)};
    GlFramebuffer fb = make_framebuffer({{GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, lobes[0].get()},
                                         {GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, lobes[1].get()},
                                         {GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, lobes[2].get()}},
                                        "convolution table's build target");
    if (!program_)
        program_ = std::make_unique<GlProgram>(
            "fullscreen.vert", "conv_table_build.frag",
            std::vector<std::string>{"HS_XU_M " + std::to_string(kConvolutionTableIntervals)});
    const struct {
        int unit;
        GLenum target;
        GLuint texture;
    } units[] = {{HS_UNIT_TABLE_C, GL_TEXTURE_2D_ARRAY, xu_tables.table_C.get()},
                 {HS_UNIT_TABLE_K_TT, GL_TEXTURE_2D, xu_tables.table_K_TT.get()},
                 {HS_UNIT_TABLE_K_TRT, GL_TEXTURE_2D, xu_tables.table_K_TRT.get()},
                 {HS_UNIT_TABLE_C4, GL_TEXTURE_2D_ARRAY, xu_tables.table_C4.get()},
                 {HS_UNIT_XU_FIT_TT, GL_TEXTURE_2D, fibre.fit_tt()},
                 {HS_UNIT_XU_FIT_TRT, GL_TEXTURE_2D_ARRAY, fibre.fit_trt()}};
    for (const auto& u : units) {
        glActiveTexture(GLenum(GL_TEXTURE0 + u.unit));
        glBindTexture(u.target, u.texture);
    }
    glBindBufferBase(GL_UNIFORM_BUFFER, HS_BINDING_FIBER, fibre.buffer());
    program_->use();
    program_->set("u_quadrature_intervals", kConvolutionTableIntervals);
    // xu's light-independent fits (glsl/hs_xu_fits.glsl), as the shading pass sets them
    program_->set("u_xu_fit_axes", fibre.fit_axes());
    const std::vector<glm::vec2>& split = fibre.fit_split();
    for (size_t l = 0; l < split.size(); ++l)
        program_->set(("u_xu_fit_split[" + std::to_string(l) + "]").c_str(), split[l]);
    glViewport(0, 0, width, height);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    // the three targets back, into the table's layout (x fastest, then y, then z = block x phi + k)
    std::vector<float> rgba(size_t(width) * size_t(height) * 4), texels(s.texels() * 3);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fb.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (int lobe = 0; lobe < 3; ++lobe) {
        glReadBuffer(GLenum(GL_COLOR_ATTACHMENT0 + lobe));
        glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
        for (int node = 0; node < s.nodes; ++node)
            for (int k = 0; k < s.phi; ++k)
                for (int j = 0; j < s.d; ++j)
                    for (int i = 0; i < s.h; ++i) {
                        size_t from = (size_t(node * s.d + j) * size_t(width) + size_t(k * s.h + i)) * 4;
                        size_t block = size_t(node * 3 + lobe);
                        size_t to =
                            ((block * size_t(s.phi) + size_t(k)) * size_t(s.d) + size_t(j)) * size_t(s.h) + size_t(i);
                        for (int c = 0; c < 3; ++c) texels[3 * to + size_t(c)] = rgba[from + size_t(c)];
                    }
    }
    return texels;
}

void ConvolutionTableTexture::ensure_built(const ShadingTextures& xu_tables, const FibreBlock& fibre) const {
    if (!stale_ && texture_.get() != 0) return;
    auto t0 = std::chrono::steady_clock::now();
    const ConvolutionTableSize s = shader_convolution_table_size();
    std::vector<float> texels =
        build_ == TableBuild::Gpu
            ? build_on_gpu(xu_tables, fibre)
            : build_convolution_table(params_, ConvolutionTableSource::Xu, s, kConvolutionTableIntervals).texels;
    texture_ = texture_3d(GL_RGB32F, {s.h, s.d, s.phi * s.nodes * 3}, {GL_RGB, GL_FLOAT, texels.data()});
    stale_ = false;
    ++builds_;
    build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace hairshade
