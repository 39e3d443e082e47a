// make_framebuffer and check_framebuffer.
#include "gpu/gl_framebuffers.h"

#include <cstdio>
#include <string>
#include <vector>

#include "input_error.h"

namespace hairshade {

void check_framebuffer(const char* what) {
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE) return;
    char hex[16];
    std::snprintf(hex, sizeof hex, "%04x", status);
    throw InputError(std::string("the GL driver cannot make the ") + what + " (framebuffer status 0x" + hex + ")");
}

GlFramebuffer make_framebuffer(std::initializer_list<Attachment> attachments, const char* what) {
    GlFramebuffer f(gl_create_framebuffer());
    glBindFramebuffer(GL_FRAMEBUFFER, f.get());
    std::vector<GLenum> colours;
    for (const Attachment& a : attachments) {
        if (a.target == GL_RENDERBUFFER)
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, a.point, GL_RENDERBUFFER, a.name);
        else
            glFramebufferTexture2D(GL_FRAMEBUFFER, a.point, a.target, a.name, 0);
        if (a.point >= GL_COLOR_ATTACHMENT0 && a.point <= GL_COLOR_ATTACHMENT15) colours.push_back(a.point);
    }
    if (colours.size() > 1) glDrawBuffers(GLsizei(colours.size()), colours.data());
    check_framebuffer(what);
    return f;
}

GlFramebuffer framebuffer_of(const GlTexture& colour, const char* what) {
    return make_framebuffer({{GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour.get()}}, what);
}

} // namespace hairshade
