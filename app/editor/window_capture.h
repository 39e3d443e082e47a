// The whole window as drawn (panel included): the default framebuffer's back buffer read back.
#pragma once
#include <string>

#include "image/image.h"

namespace hairshade {

// RGB in [0, 1], row 0 at the top; call after the frame is drawn and before it is swapped.
Image read_window_pixels(int framebuffer_width, int framebuffer_height);

// read_window_pixels written to .png (or .exr) atomically; InputError for a bad path.
void save_window_screenshot(const std::string& path, int framebuffer_width, int framebuffer_height);

} // namespace hairshade
