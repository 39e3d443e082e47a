// Owning handles for OpenGL objects (buffers, textures, framebuffers, renderbuffers, vertex arrays, queries).
#pragma once
#include <glad/gl.h>

#include <atomic>
#include <utility>

namespace hairshade {

// GL objects alive in this process that the engine's handles own (for soak tests: a count that grows without bound
// is a leak).
inline std::atomic<long> gl_live_objects{0};

// A GL name with its delete function; move-only. Must be destroyed while its context is current.
template <void (*Delete)(GLuint)>
class GlHandle {
public:
    GlHandle() = default;
    explicit GlHandle(GLuint id) : id_(id) {
        if (id_) ++gl_live_objects;
    }
    GlHandle(const GlHandle&) = delete;
    GlHandle& operator=(const GlHandle&) = delete;
    GlHandle(GlHandle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    GlHandle& operator=(GlHandle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    ~GlHandle() { reset(); }
    void reset() {
        if (id_) {
            Delete(id_);
            --gl_live_objects;
        }
        id_ = 0;
    }
    GLuint get() const { return id_; }
    explicit operator bool() const { return id_ != 0; }

private:
    GLuint id_ = 0;
};

namespace gl_delete {
inline void buffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void texture(GLuint id) { glDeleteTextures(1, &id); }
inline void framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void renderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void query(GLuint id) { glDeleteQueries(1, &id); }
inline void program(GLuint id) { glDeleteProgram(id); }
} // namespace gl_delete

using GlBuffer = GlHandle<gl_delete::buffer>;
using GlTexture = GlHandle<gl_delete::texture>;
using GlFramebuffer = GlHandle<gl_delete::framebuffer>;
using GlRenderbuffer = GlHandle<gl_delete::renderbuffer>;
using GlVertexArray = GlHandle<gl_delete::vertex_array>;
using GlQuery = GlHandle<gl_delete::query>;
using GlProgramHandle = GlHandle<gl_delete::program>;

inline GLuint gl_create_buffer() {
    GLuint id = 0;
    glGenBuffers(1, &id);
    return id;
}
inline GLuint gl_create_texture() {
    GLuint id = 0;
    glGenTextures(1, &id);
    return id;
}
inline GLuint gl_create_framebuffer() {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    return id;
}
inline GLuint gl_create_renderbuffer() {
    GLuint id = 0;
    glGenRenderbuffers(1, &id);
    return id;
}
inline GLuint gl_create_vertex_array() {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    return id;
}
inline GLuint gl_create_query() {
    GLuint id = 0;
    glGenQueries(1, &id);
    return id;
}

} // namespace hairshade
