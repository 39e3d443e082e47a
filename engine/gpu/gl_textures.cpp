// The texture helpers: glTexImage* or glTexStorage2D and the sampling parameters.
#include "gpu/gl_textures.h"

#include <stdexcept>

namespace hairshade {

namespace {

void unpack_tightly() {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
}

GlTexture bound_texture(GLenum target) {
    GlTexture t(gl_create_texture());
    glBindTexture(target, t.get());
    return t;
}

void set_sampling(GLenum target, const Sampling& s) {
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, s.min_filter);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, s.mag_filter);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, s.wrap_s);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, s.wrap_t);
    if (target != GL_TEXTURE_3D) return;
    glTexParameteri(target, GL_TEXTURE_WRAP_R, s.wrap_r);
    const float border[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, border);
}

} // namespace

GlTexture texture_2d(GLenum internal_format, int width, int height, const PixelData& data, const Sampling& s) {
    GlTexture t = bound_texture(GL_TEXTURE_2D);
    unpack_tightly();
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), width, height, 0, data.format, data.type, data.pixels);
    set_sampling(GL_TEXTURE_2D, s);
    return t;
}

void update_texture_2d(const GlTexture& texture, int width, int height, const PixelData& data) {
    glBindTexture(GL_TEXTURE_2D, texture.get());
    unpack_tightly();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, data.format, data.type, data.pixels);
}

GlTexture texture_2d_array(GLenum internal_format, int width, int height, int layers, const PixelData& data,
                           const Sampling& s) {
    GlTexture t = bound_texture(GL_TEXTURE_2D_ARRAY);
    unpack_tightly();
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GLint(internal_format), width, height, layers, 0, data.format, data.type,
                 data.pixels);
    set_sampling(GL_TEXTURE_2D_ARRAY, s);
    return t;
}

GlTexture texture_3d(GLenum internal_format, glm::ivec3 dims, const PixelData& data, const Sampling& s) {
    return texture_3d_mipmapped(internal_format, {dims}, {data}, s);
}

GlTexture texture_3d_mipmapped(GLenum internal_format, const std::vector<glm::ivec3>& dims,
                               const std::vector<PixelData>& levels, const Sampling& s) {
    if (dims.empty() || dims.size() != levels.size())
        throw std::invalid_argument("texture_3d_mipmapped: one size per level, at least one level");
    GlTexture t = bound_texture(GL_TEXTURE_3D);
    unpack_tightly();
    for (size_t l = 0; l < dims.size(); ++l)
        glTexImage3D(GL_TEXTURE_3D, GLint(l), GLint(internal_format), dims[l].x, dims[l].y, dims[l].z, 0,
                     levels[l].format, levels[l].type, levels[l].pixels);
    set_sampling(GL_TEXTURE_3D, s);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, GLint(dims.size()) - 1);
    return t;
}

GlTexture multisample_texture(GLenum internal_format, int width, int height, int samples) {
    GlTexture t = bound_texture(GL_TEXTURE_2D_MULTISAMPLE);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, internal_format, width, height, GL_TRUE);
    return t;
}

GlTexture render_target_texture(GLenum internal_format, int width, int height) {
    GlTexture t = bound_texture(GL_TEXTURE_2D);
    glTexStorage2D(GL_TEXTURE_2D, 1, internal_format, width, height);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return t;
}

} // namespace hairshade
