// Framebuffer objects: attachments, the completeness check and its message.
#pragma once
#include <initializer_list>

#include "gpu/gl_objects.h"

namespace hairshade {

// One attachment: the point (GL_COLOR_ATTACHMENTi, GL_DEPTH_ATTACHMENT), and GL_RENDERBUFFER or the
// texture's target (GL_TEXTURE_2D, GL_TEXTURE_2D_MULTISAMPLE) with its name.
struct Attachment {
    GLenum point;
    GLenum target;
    GLuint name;
};

// Throws InputError "the GL driver cannot make the <what> (framebuffer status 0x....)" unless the bound
// framebuffer is complete.
void check_framebuffer(const char* what);

// A framebuffer of these attachments, its colour attachments the draw buffers in the order given; checked
// (check_framebuffer) and left bound to GL_FRAMEBUFFER.
GlFramebuffer make_framebuffer(std::initializer_list<Attachment> attachments, const char* what);
// The common case: one 2D texture as colour attachment 0.
GlFramebuffer framebuffer_of(const GlTexture& colour, const char* what);

} // namespace hairshade
