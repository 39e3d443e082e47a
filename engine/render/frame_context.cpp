// FrameContext: the view uniforms, the two draws every pass uses and the per-pass wall clock.
#include "render/frame_context.h"

#include <algorithm>

#include <glm/gtc/matrix_inverse.hpp>

namespace hairshade {

void FrameContext::set_view_uniforms(GlProgram& p) const {
    p.set("u_view_projection", view_projection);
    p.set("u_inverse_view_projection", glm::inverse(view_projection));
    p.set("u_camera_position", camera.eye_position());
    p.set("u_camera_forward", camera.forward());
    p.set("u_orthographic", camera.orthographic ? 1 : 0);
    p.set("u_width_scale", width_scale);
    p.set("u_viewport", glm::vec2(float(settings.width), float(settings.height)));
}

// warming: one segment only. llvmpipe compiles a shader variant at its first draw, which would
// otherwise land in the first frame's timings.
void FrameContext::draw_ribbons() const {
    if (strip) {
        size_t n = warming ? std::min<size_t>(indices, 4) : indices;
        glEnable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
        if (n) glDrawElements(GL_TRIANGLE_STRIP, GLsizei(n), GL_UNSIGNED_INT, nullptr);
        glDisable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
        return;
    }
    size_t n = warming ? std::min<size_t>(segments, 1) : segments;
    if (n) glDrawElements(GL_TRIANGLES, GLsizei(6 * n), GL_UNSIGNED_INT, nullptr);
}

void FrameContext::draw_ribbons(size_t first, size_t count) const {
    if (strip || warming) {
        if (first == 0) draw_ribbons();
        return;
    }
    first = std::min(first, segments), count = std::min(count, segments - first);
    if (count)
        glDrawElements(GL_TRIANGLES, GLsizei(6 * count), GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(6 * first * sizeof(GLuint)));
}

void FrameContext::draw_fullscreen() const {
    if (warming) glScissor(0, 0, 1, 1), glEnable(GL_SCISSOR_TEST);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_SCISSOR_TEST);
}

double FrameContext::wall_mark() {
    if (!settings.time_passes) return 0.0;
    glFinish();
    auto now = std::chrono::steady_clock::now();
    double ms = std::chrono::duration<double, std::milli>(now - last_mark).count();
    last_mark = now;
    return ms;
}

} // namespace hairshade
