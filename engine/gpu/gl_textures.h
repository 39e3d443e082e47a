// Texture creation: sampled 2D, 2D array and 3D (with a mip pyramid) textures, multisample and render targets.
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "gpu/gl_objects.h"

namespace hairshade {

// Client pixels for an upload: GL format (GL_RED, GL_RGB, GL_RGBA), type (GL_FLOAT, GL_UNSIGNED_BYTE),
// tightly packed rows (the helpers set GL_UNPACK_ALIGNMENT 1), first row first; nullptr: undefined texels.
struct PixelData {
    GLenum format = GL_RGBA;
    GLenum type = GL_FLOAT;
    const void* pixels = nullptr;
};

// Filters and wraps; wrap_r applies to 3D textures only. 3D textures get border colour 0 for GL_CLAMP_TO_BORDER.
struct Sampling {
    GLint min_filter = GL_LINEAR, mag_filter = GL_LINEAR;
    GLint wrap_s = GL_CLAMP_TO_EDGE, wrap_t = GL_CLAMP_TO_EDGE, wrap_r = GL_CLAMP_TO_EDGE;
};

// Each leaves its texture bound to its target on the active unit.
GlTexture texture_2d(GLenum internal_format, int width, int height, const PixelData& data, const Sampling& s = {});
// Replaces all texels of a 2D texture of that size (glTexSubImage2D).
void update_texture_2d(const GlTexture& texture, int width, int height, const PixelData& data);
GlTexture texture_2d_array(GLenum internal_format, int width, int height, int layers, const PixelData& data,
                           const Sampling& s = {});
// One level; GL_TEXTURE_MAX_LEVEL 0.
GlTexture texture_3d(GLenum internal_format, glm::ivec3 dims, const PixelData& data, const Sampling& s = {});
// Every level as given (levels[l] of size dims[l], l = 0 the finest), GL_TEXTURE_MAX_LEVEL the last.
GlTexture texture_3d_mipmapped(GLenum internal_format, const std::vector<glm::ivec3>& dims,
                               const std::vector<PixelData>& levels, const Sampling& s);
// Storage for glTexImage2DMultisample with fixed sample locations, for a framebuffer to render into.
GlTexture multisample_texture(GLenum internal_format, int width, int height, int samples);
// Immutable storage of one level, GL_NEAREST, for a framebuffer to render into and passes to texelFetch.
GlTexture render_target_texture(GLenum internal_format, int width, int height);

} // namespace hairshade
