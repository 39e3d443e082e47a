// glReadPixels of framebuffer 0's back buffer into an Image.
#include "window_capture.h"

#include <glad/gl.h>

#include <vector>

namespace hairshade {

Image read_window_pixels(int w, int h) {
    Image out(w, h, 3);
    std::vector<unsigned char> rgba(size_t(w) * h * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    for (int y = 0; y < h; ++y) // GL's rows go up from the bottom
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) out.at(x, y, c) = float(rgba[(size_t(h - 1 - y) * w + x) * 4 + c]) / 255.0f;
    return out;
}

void save_window_screenshot(const std::string& path, int w, int h) { write_image(path, read_window_pixels(w, h)); }

} // namespace hairshade
