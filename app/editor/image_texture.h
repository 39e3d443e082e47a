// A GL texture holding an RGB image for ImGui to draw (the viewport's last frame), replaced when the image changes.
#pragma once
#include <cstdint>
#include "gpu/gl_objects.h"
#include "image/image.h"

namespace hairshade {

class ImageTexture {
public:
    // Display-encoded RGB in [0, 1], row 0 at the top (HairRenderer::read_display); needs a current context.
    void upload(const Image& display);
    // The same from an RGBA8 framebuffer's colour attachment 0 (GL's rows, bottom first: flipped on the way),
    // copied on the GPU (glBlitFramebuffer): upload(read back) without the read back, the same texels.
    void copy_from(unsigned framebuffer, int width, int height);
    // For ImGui::Image / ImDrawList::AddImage: (ImTextureID)(intptr_t)id(); uv (0, 0) is the image's top left.
    unsigned id() const { return texture_.get(); }
    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return !texture_; }
    uint64_t uploads() const { return uploads_; }

private:
    void set_filters(); // linear, so that a magnified image shows no hard pixel edges
    GlTexture texture_;
    GlFramebuffer target_; // texture_ as a blit's destination (copy_from)
    uint64_t uploads_ = 0;
    int width_ = 0, height_ = 0;
};

} // namespace hairshade
