// HairRenderer: the order of the passes of one frame (DESIGN §6) over the scene's GPU resources (render/passes/).
#include "render/hair_renderer.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <tuple>

#include "glsl_mirror.h"
#include "gpu/gl_driver.h"
#include "input_error.h"
#include "render/frame_context.h"
#include "render/gpu_scene.h"
#include "render/passes/background_pass.h"
#include "render/passes/deferred_shading_pass.h"
#include "render/passes/display_pass.h"
#include "render/passes/forward_shading_pass.h"
#include "render/passes/picking_pass.h"
#include "render/passes/visibility_pass.h"

namespace hairshade {

struct HairRenderer::Impl {
    GpuScene scene;
    FrameTargets targets;
    bool timed = real_gpu_timers(); // GL_TIME_ELAPSED queries that measure GPU time
    bool last_frame_deferred = false;

    VisibilityPass visibility;
    DeferredShadingPass deferred_shading;
    BackgroundPass background;
    ForwardShadingPass forward_shading;
    DisplayPass display;
    PickingPass picking;

    // The frame, after a warm-up of the same passes when the targets or the method are new.
    std::tuple<int, int, int, int, int, bool> warmed_key{-1, -1, -1, -1, -1, false};
    FrameStats render(const Camera& cam, const RenderSettings& s, const ProgressFn& progress) {
        std::tuple<int, int, int, int, int, bool> key{s.width,       s.height,    s.samples,
                                                      int(s.method), int(s.path), s.depth_prepass};
        if (key != warmed_key) {
            render_frame(cam, s, progress, true);
            warmed_key = key;
        }
        return render_frame(cam, s, progress, false);
    }

    FrameStats render_frame(const Camera& cam, const RenderSettings& s, const ProgressFn& progress, bool warming) {
        auto start = std::chrono::steady_clock::now();
        check_settings(s, scene.inputs());
        GLint max_samples = 1;
        glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
        int samples = std::clamp(s.samples, 1, std::max(1, int(max_samples)));
        targets.ensure(s.width, s.height, samples);
        FrameStats stats;
        stats.samples = samples;
        stats.gpu_timed = timed;

        LevelOfDetail lod = scene.hair.level_of_detail(cam, s, stats);
        FrameContext f{s, cam, cam.projection(float(s.width) / float(s.height)) * cam.view(), stats, progress};
        f.timed = timed, f.warming = warming, f.segments = lod.segments, f.width_scale = lod.width_scale;
        glViewport(0, 0, s.width, s.height);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        glDisable(GL_SCISSOR_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        scene.bind(targets);
        f.last_mark = std::chrono::steady_clock::now();

        last_frame_deferred = s.path == ShadingPath::Deferred;
        if (last_frame_deferred) {
            visibility.run(f, targets);
            deferred_shading.run(f, targets, scene);
        } else {
            background.run(f, targets);
            forward_shading.run(f, targets, scene);
        }
        display.run(f, targets);

        stats.background_ms = background.timer.take_ms();
        stats.prepass_ms = visibility.timer.take_ms() + forward_shading.prepass_timer.take_ms();
        stats.shading_ms = deferred_shading.slices.take_ms() + forward_shading.slices.take_ms();
        stats.resolve_ms = forward_shading.resolve_timer.take_ms() + display.timer.take_ms();
        stats.gpu_ms = stats.background_ms + stats.prepass_ms + stats.shading_ms + stats.resolve_ms;
        GLenum err = glGetError();
        if (err != GL_NO_ERROR) throw std::runtime_error("GL error 0x" + std::to_string(err) + " during the frame");
        stats.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        return stats;
    }
};

HairRenderer::HairRenderer() : impl_(std::make_unique<Impl>()) {}
HairRenderer::~HairRenderer() = default;

void HairRenderer::set_hair(const StrandSet& hair) { impl_->scene.hair.upload(hair); }
void HairRenderer::set_lights(const std::vector<SrbfLight>& lights) { impl_->scene.lights.set_lights(lights); }
void HairRenderer::set_environment(const Image& equirect) { impl_->scene.textures.set_environment(equirect); }
void HairRenderer::set_reference_directions(const std::vector<EnvDirection>& directions) {
    impl_->scene.lights.set_directions(directions);
}
void HairRenderer::set_params(const FiberParams& p) {
    impl_->scene.fibre.set(p);
    impl_->scene.conv_table.set_params(p); // rebuilt on the next table frame
}

void HairRenderer::set_shadowing(const DensityVolume* volume, const TransmittanceGrid* grid, float extinction) {
    if (!volume || !grid) return impl_->scene.shadows.clear();
    impl_->scene.shadows.set(*volume, *grid, extinction);
}

size_t HairRenderer::light_count() const { return impl_->scene.lights.light_count(); }
size_t HairRenderer::direction_count() const { return impl_->scene.lights.direction_count(); }

FrameStats HairRenderer::render(const Camera& camera, const RenderSettings& settings, const ProgressFn& progress) {
    return impl_->render(camera, settings, progress);
}

Image HairRenderer::read_linear() const { return impl_->targets.read(impl_->targets.linear_fbo.get(), GL_FLOAT); }
Image HairRenderer::read_display() const {
    return impl_->targets.read(impl_->targets.display_fbo.get(), GL_UNSIGNED_BYTE);
}

void HairRenderer::set_strand_modifiers(const std::vector<glm::vec4>& modifiers) {
    impl_->scene.hair.set_modifiers(modifiers);
}

std::vector<uint32_t> HairRenderer::strands_in_disc(float x, float y, float radius) {
    if (!impl_->last_frame_deferred) return {};
    return impl_->picking.strands_in_disc(impl_->targets, impl_->scene.hair.vertex_array(), x, y, radius);
}

int HairRenderer::frame_width() const { return impl_->targets.width; }
int HairRenderer::frame_height() const { return impl_->targets.height; }

} // namespace hairshade
