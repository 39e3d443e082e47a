// ImageTexture: RGBA8 texture storage, uploaded with row 0 first so that texture t = 0 is the image's top.
#include "image_texture.h"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hairshade {

ImageTexture::~ImageTexture() {
    if (texture_) glDeleteTextures(1, &texture_);
}

void ImageTexture::upload(const Image& display) {
    if (display.width < 1 || display.height < 1 || display.channels < 3) return;
    std::vector<unsigned char> rgba(size_t(display.width) * display.height * 4, 255);
    for (int y = 0; y < display.height; ++y)
        for (int x = 0; x < display.width; ++x)
            for (int c = 0; c < 3; ++c)
                rgba[(size_t(y) * display.width + x) * 4 + c] =
                    (unsigned char)std::lround(std::clamp(display.at(x, y, c), 0.0f, 1.0f) * 255.0f);
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    if (!texture_) glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    if (display.width != width_ || display.height != height_)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, display.width, display.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     rgba.data());
    else
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, display.width, display.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, GLuint(previous));
    width_ = display.width, height_ = display.height;
}

} // namespace hairshade
