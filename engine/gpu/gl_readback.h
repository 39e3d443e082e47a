// Reading pixels back: a framebuffer's colour as RGB rows top row first, and raw RGBA rectangles.
#pragma once
#include <vector>

#include "gpu/gl_objects.h"

namespace hairshade {

// The RGB of `framebuffer`'s read buffer (0: the default framebuffer's, as glReadBuffer chose), width x height
// from the bottom-left corner, as width * height * 3 floats, x fastest, row 0 at the top (GL's rows go up
// from the bottom): the pixels of a 3-channel image/image.h Image. type GL_FLOAT: the values as they are;
// GL_UNSIGNED_BYTE: each byte / 255.
std::vector<float> read_framebuffer_rgb(GLuint framebuffer, int width, int height, GLenum type);

// RGBA floats of the bound read framebuffer's rectangle (x, y from the bottom-left), in GL's order: the
// bottom row first.
std::vector<float> read_rgba_floats(int x, int y, int width, int height);

} // namespace hairshade
