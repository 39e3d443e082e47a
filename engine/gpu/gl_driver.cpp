// The driver's name and timer queries, from the current context.
#include "gpu/gl_driver.h"

#include <glad/gl.h>

namespace hairshade {

bool software_gl(const std::string& renderer) {
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "Software"})
        if (renderer.find(name) != std::string::npos) return true;
    return false;
}

std::string current_gl_renderer() {
    const GLubyte* name = glGetString(GL_RENDERER);
    return name ? std::string(reinterpret_cast<const char*>(name)) : std::string();
}

bool real_gpu_timers() {
    GLint bits = 0;
    glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &bits);
    return bits > 0 && !software_gl(current_gl_renderer());
}

} // namespace hairshade
