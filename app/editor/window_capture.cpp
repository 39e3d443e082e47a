// glReadPixels of framebuffer 0's back buffer into an Image.
#include "window_capture.h"

#include "gpu/gl_readback.h"

namespace hairshade {

Image read_window_pixels(int w, int h) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    Image out(w, h, 3);
    out.pixels = read_framebuffer_rgb(0, w, h, GL_UNSIGNED_BYTE);
    return out;
}

void save_window_screenshot(const std::string& path, int w, int h) { write_image(path, read_window_pixels(w, h)); }

} // namespace hairshade
