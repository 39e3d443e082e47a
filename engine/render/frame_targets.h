// The frame's render targets: MSAA colour and depth (forward), the MSAA visibility target (deferred),
// the resolved linear image and the display image; remade when the size or sample count changes.
#pragma once
#include "gpu/gl_objects.h"
#include "image/image.h"

namespace hairshade {

struct FrameTargets {
    int width = 0, height = 0, samples = 0;
    GlRenderbuffer msaa_color, msaa_depth; // the depth is shared by the colour and the visibility target
    GlTexture vis_tangent, vis_position;   // xyz tangent and strand, xyz world position, per sample
    GlFramebuffer msaa_fbo, visibility_fbo, linear_fbo, display_fbo;
    GlTexture linear_tex, display_tex; // RGBA32F radiance, RGBA8 display-encoded

    void ensure(int w, int h, int s);
    // The last frame's linear RGB (GL_FLOAT) or display RGB (GL_UNSIGNED_BYTE), top row first.
    Image read(GLuint fbo, GLenum type) const;
};

} // namespace hairshade
