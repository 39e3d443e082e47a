// What the passes of one frame share: settings, view, the strands drawn, warm-up, the wall clock, the stats.
#pragma once
#include <chrono>
#include <cstddef>

#include <glm/mat4x4.hpp>

#include "gpu/gl_program.h"
#include "progress.h"
#include "render/camera.h"
#include "render/hair_renderer.h"
#include "render/render_settings.h"

namespace hairshade {

struct FrameContext {
    const RenderSettings& settings;
    const Camera& camera;
    glm::mat4 view_projection;
    FrameStats& stats;
    const ProgressFn& progress;
    bool timed = false;   // GPU timer queries (real_gpu_timers)
    bool warming = false; // the warm-up frame: one segment, one pixel, at most two slices
    size_t segments = 0;  // index-buffer segments drawn (level of detail)
    size_t indices = 0;
    bool strip = false;
    float width_scale = 1.0f; // ribbon half-width / radius (level of detail widens the strands it keeps)

    // The camera uniforms of glsl/hair_buffers.glsl and the full-screen passes.
    void set_view_uniforms(GlProgram& p) const;
    // The strands as ribbons (hair_ribbon.vert; the hair's vertex array bound), or one full-screen triangle.
    void draw_ribbons() const;
    // The segments [first, first + count) of the triangle topology (strips: all of them, at first 0 only).
    void draw_ribbons(size_t first, size_t count) const;
    void draw_fullscreen() const;

    // With settings.time_passes: waits for the GPU and returns the wall time since the last mark; else 0.
    double wall_mark();
    std::chrono::steady_clock::time_point last_mark = std::chrono::steady_clock::now();
};

} // namespace hairshade
