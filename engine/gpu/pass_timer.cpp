// PassTimer: one GL query object reused frame after frame.
#include "gpu/pass_timer.h"

namespace hairshade {

void PassTimer::begin(bool enabled) {
    if (!enabled) return;
    if (!query_) query_ = GlQuery(gl_create_query());
    glBeginQuery(GL_TIME_ELAPSED, query_.get());
    running_ = true;
}

void PassTimer::end() {
    if (!running_) return;
    glEndQuery(GL_TIME_ELAPSED);
    running_ = false;
    pending_ = true;
}

double PassTimer::take_ms() {
    if (!pending_) return 0.0;
    pending_ = false;
    GLuint64 ns = 0;
    glGetQueryObjectui64v(query_.get(), GL_QUERY_RESULT, &ns);
    return double(ns) * 1e-6;
}

} // namespace hairshade
