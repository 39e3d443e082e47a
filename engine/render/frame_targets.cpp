// FrameTargets: renderbuffers, multisample and single-sample textures and their framebuffers.
#include "render/frame_targets.h"

#include <stdexcept>

#include "gpu/gl_framebuffers.h"
#include "gpu/gl_readback.h"
#include "gpu/gl_textures.h"

namespace hairshade {

namespace {

GlRenderbuffer multisample_renderbuffer(GLenum format, int w, int h, int s) {
    GlRenderbuffer r(gl_create_renderbuffer());
    glBindRenderbuffer(GL_RENDERBUFFER, r.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, format, w, h);
    return r;
}

} // namespace

void FrameTargets::ensure(int w, int h, int s) {
    if (w == width && h == height && s == samples && msaa_fbo) return;
    width = w, height = h, samples = s;
    msaa_color = multisample_renderbuffer(GL_RGBA32F, w, h, s);
    msaa_depth = multisample_renderbuffer(GL_DEPTH_COMPONENT32F, w, h, s);
    msaa_fbo = make_framebuffer({{GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color.get()},
                                 {GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth.get()}},
                                "multisampled colour target");
    vis_tangent = multisample_texture(GL_RGBA32F, w, h, s);
    vis_position = multisample_texture(GL_RGBA32F, w, h, s);
    visibility_fbo = make_framebuffer({{GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, vis_tangent.get()},
                                       {GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D_MULTISAMPLE, vis_position.get()},
                                       {GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth.get()}},
                                      "visibility target");
    linear_tex = render_target_texture(GL_RGBA32F, w, h);
    linear_fbo = framebuffer_of(linear_tex, "linear target");
    display_tex = render_target_texture(GL_RGBA8, w, h);
    display_fbo = framebuffer_of(display_tex, "display target");
}

Image FrameTargets::read(GLuint fbo, GLenum type) const {
    if (!fbo) throw std::logic_error("no frame rendered yet");
    Image out(width, height, 3);
    out.pixels = read_framebuffer_rgb(fbo, width, height, type);
    return out;
}

} // namespace hairshade
