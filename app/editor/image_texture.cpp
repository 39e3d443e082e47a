// ImageTexture: RGBA8 texture storage, uploaded with row 0 first so that texture t = 0 is the image's top.
#include "image_texture.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gpu/gl_textures.h"

namespace hairshade {

void ImageTexture::upload(const Image& display) {
    if (display.width < 1 || display.height < 1 || display.channels < 3) return;
    std::vector<unsigned char> rgba(size_t(display.width) * display.height * 4, 255);
    for (int y = 0; y < display.height; ++y)
        for (int x = 0; x < display.width; ++x)
            for (int c = 0; c < 3; ++c)
                rgba[(size_t(y) * display.width + x) * 4 + c] =
                    (unsigned char)std::lround(std::clamp(display.at(x, y, c), 0.0f, 1.0f) * 255.0f);
    GLint previous = 0; // ImGui's binding, restored
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    const PixelData pixels{GL_RGBA, GL_UNSIGNED_BYTE, rgba.data()};
    if (texture_ && display.width == width_ && display.height == height_)
        update_texture_2d(texture_, display.width, display.height, pixels);
    else
        texture_ = texture_2d(GL_RGBA8, display.width, display.height, pixels);
    // magnified (a viewport scale below 1, the coarse first frame) without hard pixel edges
    glBindTexture(GL_TEXTURE_2D, texture_.get());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, GLuint(previous));
    width_ = display.width, height_ = display.height;
    ++uploads_;
}

} // namespace hairshade
