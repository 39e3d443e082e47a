// upload_buffer: glBufferData through a binding point left as it was found (unbound).
#include "gpu/gl_buffers.h"

namespace hairshade {

void upload_buffer(GlBuffer& buffer, GLenum target, const void* data, size_t bytes) {
    if (!buffer) buffer = GlBuffer(gl_create_buffer());
    glBindBuffer(target, buffer.get());
    glBufferData(target, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
    glBindBuffer(target, 0);
}

} // namespace hairshade
