// glReadPixels with pack alignment 1, and the row flip into an Image.
#include "gpu/gl_readback.h"

#include <stdexcept>

namespace hairshade {

std::vector<float> read_framebuffer_rgb(GLuint framebuffer, int width, int height, GLenum type) {
    if (type != GL_FLOAT && type != GL_UNSIGNED_BYTE)
        throw std::invalid_argument("read_framebuffer_rgb: type must be GL_FLOAT or GL_UNSIGNED_BYTE");
    std::vector<float> out(size_t(width) * height * 3);
    std::vector<float> rgba(type == GL_FLOAT ? size_t(width) * height * 4 : 0);
    std::vector<unsigned char> bytes(type == GL_UNSIGNED_BYTE ? size_t(width) * height * 4 : 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    if (type == GL_FLOAT)
        glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    else
        glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
    for (int y = 0; y < height; ++y) // GL's rows go up from the bottom
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c) {
                size_t i = (size_t(height - 1 - y) * width + x) * 4 + c;
                out[(size_t(y) * width + x) * 3 + c] = type == GL_FLOAT ? rgba[i] : float(bytes[i]) / 255.0f;
            }
    return out;
}

std::vector<float> read_rgba_floats(int x, int y, int width, int height) {
    std::vector<float> rgba(size_t(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, width, height, GL_RGBA, GL_FLOAT, rgba.data());
    return rgba;
}

} // namespace hairshade
