// ImageTexture: RGBA8 texture storage, uploaded with row 0 first so that texture t = 0 is the image's top.
#include "image_texture.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gpu/gl_framebuffers.h"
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
    if (display.width != width_ || display.height != height_) target_ = GlFramebuffer{};
    set_filters();
    glBindTexture(GL_TEXTURE_2D, GLuint(previous));
    width_ = display.width, height_ = display.height;
    ++uploads_;
}

void ImageTexture::set_filters() {
    // magnified (a viewport scale below 1, the coarse first frame) without hard pixel edges
    glBindTexture(GL_TEXTURE_2D, texture_.get());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
}

void ImageTexture::copy_from(unsigned framebuffer, int width, int height) {
    if (width < 1 || height < 1 || !framebuffer) return;
    // ImGui's bindings and the scissor test, restored
    GLint previous = 0, read = 0, draw = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
    GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
    if (!texture_ || width != width_ || height != height_) {
        texture_ = texture_2d(GL_RGBA8, width, height, PixelData{GL_RGBA, GL_UNSIGNED_BYTE, nullptr});
        target_ = GlFramebuffer{};
        set_filters();
    }
    if (!target_) target_ = framebuffer_of(texture_, "viewport image");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(framebuffer));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target_.get());
    glDisable(GL_SCISSOR_TEST);
    // row 0 of the texture the image's top, as upload() stores it
    glBlitFramebuffer(0, 0, width, height, 0, height, width, 0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    if (scissor) glEnable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(read));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(draw));
    glBindTexture(GL_TEXTURE_2D, GLuint(previous));
    width_ = width, height_ = height;
    ++uploads_;
}

} // namespace hairshade
