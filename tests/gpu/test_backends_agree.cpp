// The same frame through an EGL and an OSMesa context in one process: linear readbacks agree.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "gpu/gl_context.h"
#include "hair/procedural.h"
#include "render/hair_renderer.h"

namespace hairshade {
namespace {

// Both backends are Mesa's llvmpipe behind different window-system layers, so the same shaders run
// on the same JIT. Measured (renderer of b46cbed, deferred xu path; head of 400 strands, 96 x 72, 4x MSAA,
// 5 studio lights): the EGL and OSMesa linear images are bit-identical, max difference 0, in every run.
// The tolerance stays tight (1e-5 of the brightest channel) so that only rounding, never a wrong binding
// of buffers or programs, can pass.
constexpr double kRelativeTolerance = 1e-5;

struct SmallScene {
    StrandSet hair;
    std::vector<SrbfLight> lights = studio_lights(5);
    FiberParams params;
    Camera camera;
    RenderSettings settings;
};

SmallScene small_head_scene() {
    SmallScene s;
    ProceduralHair spec;
    spec.strands = 400;
    spec.segments = 12;
    spec.radius = 0.03f;
    s.hair = generate_hair(spec);
    s.settings.width = 96;
    s.settings.height = 72;
    s.camera.yaw_deg = 30.0f;
    frame_bounds(s.camera, bounds_of(s.hair), 96.0f / 72.0f);
    return s;
}

// A renderer in the current context with the scene uploaded.
std::unique_ptr<HairRenderer> renderer_for(const SmallScene& s) {
    auto renderer = std::make_unique<HairRenderer>();
    renderer->set_hair(s.hair);
    renderer->set_lights(s.lights);
    renderer->set_params(s.params);
    renderer->set_environment(equirect_image([&](const glm::vec3& w) { return srbf_radiance(s.lights, w); }, 128, 64));
    return renderer;
}

Image render_linear(HairRenderer& renderer, const SmallScene& s) {
    renderer.render(s.camera, s.settings);
    return renderer.read_linear();
}

float largest_value(const Image& img) {
    float m = 0.0f;
    for (float v : img.pixels) m = std::max(m, std::abs(v));
    return m;
}

// max |a - b| over all channels, relative to the brightest channel of `a`; infinite for NaN or a shape mismatch.
double max_relative_difference(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) return INFINITY;
    double worst = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        double d = std::abs(double(a.pixels[i]) - double(b.pixels[i]));
        if (std::isnan(d)) return INFINITY;
        worst = std::max(worst, d);
    }
    return worst / std::max(1e-30, double(largest_value(a)));
}

TEST(Backends, EglAndOSMesaRenderTheSameLinearImage) {
    const SmallScene scene = small_head_scene();

    std::unique_ptr<GlContext> egl = create_headless_context(Backend::Egl);
    std::unique_ptr<HairRenderer> egl_renderer = renderer_for(scene);
    const Image egl_image = render_linear(*egl_renderer, scene);

    std::unique_ptr<GlContext> osmesa = create_headless_context(Backend::OSMesa);
    ASSERT_EQ(osmesa->kind(), "osmesa");
    std::unique_ptr<HairRenderer> osmesa_renderer = renderer_for(scene);
    const Image osmesa_image = render_linear(*osmesa_renderer, scene);

    ASSERT_GT(largest_value(egl_image), 0.01f) << "the EGL frame is black";
    const double difference = max_relative_difference(osmesa_image, egl_image);
    std::cout << "[ backends ] " << egl->kind() << " vs osmesa: max relative difference " << difference << "\n";
    EXPECT_LE(difference, kRelativeTolerance);

    // back to EGL: its renderer's objects are still there and it renders the same frame again
    egl->make_current();
    const Image egl_again = render_linear(*egl_renderer, scene);
    EXPECT_LE(max_relative_difference(egl_again, egl_image), kRelativeTolerance);
    egl_renderer.reset(); // each renderer goes while its own context is current

    osmesa->make_current();
    osmesa_renderer.reset();
}

} // namespace
} // namespace hairshade
