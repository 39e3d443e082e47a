// llvmpipe's loop limit (65,535 loop iterations an invocation, render_settings.h): many lights or directions
// split into additive passes add up exactly, where one pass would be cut short.
#include <gtest/gtest.h>

#include <cmath>

#include "gpu/gl_context.h"
#include "hair/procedural.h"
#include "render/camera.h"
#include "srbf/srbf_lights.h"
#include "image/env_sampling.h"
#include "render/hair_renderer.h"
#include "render/self_shadowing.h"

namespace hairshade {
namespace {

class LoopBudget : public ::testing::Test {
protected:
    void SetUp() override {
        ctx = create_headless_context(Backend::Auto);
        renderer_ = std::make_unique<HairRenderer>();
        ProceduralHair style;
        style.strands = 800, style.segments = 12, style.radius = 0.05f, style.wave = 0.6f;
        hair = generate_hair(style);
        camera.yaw_deg = 25.0f, camera.pitch_deg = 8.0f;
        settings.width = 64, settings.height = 48, settings.background = false;
        settings.max_shades = 4, settings.quadrature_intervals = 8; // the most loop iterations a light
        frame_bounds(camera, bounds_of(hair), 64.0f / 48.0f);
        renderer_->set_hair(hair);
        renderer_->set_params(FiberParams{});
    }
    // The image of `n` items (a multiple of 8) over n / 8 times the image of the eight, each in its own pass.
    double ratio_of_copies(const RenderSettings& s, int n, int pass_items = 0) {
        RenderSettings many = s, single = s;
        many.pass_items = pass_items, single.pass_items = 1;
        set_items(s.method, n);
        passes = renderer_->render(camera, many).shading_passes;
        double sum_many = image_sum(renderer_->read_linear());
        set_items(s.method, 8);
        renderer_->render(camera, single);
        return sum_many / (double(n / 8) * image_sum(renderer_->read_linear()));
    }
    // n items cycling through eight directions spread over the sphere (an item's loop cost depends on
    // where its light comes from).
    void set_items(ShadingMethod method, int n) {
        std::vector<SrbfLight> lights;
        std::vector<EnvDirection> dirs;
        for (int i = 0; i < n; ++i) {
            int j = i % 8;
            float y = 1.0f - (2.0f * float(j) + 1.0f) / 8.0f, r = std::sqrt(1.0f - y * y), a = 2.39996f * float(j);
            glm::vec3 d(r * std::cos(a), y, r * std::sin(a));
            lights.push_back({d, 0.17f, glm::vec3(1.0f)});
            dirs.push_back({d, glm::vec3(0.01f)});
        }
        if (method == ShadingMethod::Xu)
            renderer_->set_lights(lights);
        else
            renderer_->set_reference_directions(dirs);
    }
    std::unique_ptr<GlContext> ctx;
    std::unique_ptr<HairRenderer> renderer_; // made once the context is current
    Camera camera;
    RenderSettings settings;
    int passes = 0;
    StrandSet hair;
};

TEST_F(LoopBudget, OneHundredTwentyEightLightsAddUp) {
    double r = ratio_of_copies(settings, 128);
    std::printf("[ budget   ] 128 lights, m = 8, 4 shades: %d passes, sum / (16 x eight) = %.6f\n", passes, r);
    EXPECT_GT(passes, 1);
    EXPECT_NEAR(r, 1.0, 1e-4);
}

TEST_F(LoopBudget, ReferenceDirectionsAddUp) {
    RenderSettings s = settings;
    s.method = ShadingMethod::Reference;
    s.reference_chunk = 100000; // the budget, not the progress chunk, must split the passes
    double r = ratio_of_copies(s, 2048);
    std::printf("[ budget   ] 2048 directions, 4 shades: %d passes, ratio %.6f\n", passes, r);
    EXPECT_NEAR(r, 1.0, 1e-4);
}

// With self-shadowing the reference marches the density once a direction (up to 64 steps more a direction).
TEST_F(LoopBudget, ShadowedReferenceDirectionsAddUp) {
    SelfShadowing shadowing;
    ShadowOptions o;
    o.enabled = true;
    shadowing.update(hair, studio_lights(2), o);
    renderer_->set_shadowing(&shadowing.volume(), &shadowing.grid(), o.extinction);
    RenderSettings s = settings;
    s.method = ShadingMethod::Reference, s.shadows = true;
    s.reference_chunk = 100000;
    double r = ratio_of_copies(s, 1024);
    std::printf("[ budget   ] 1024 shadowed directions, 4 shades: %d passes, ratio %.6f\n", passes, r);
    EXPECT_NEAR(r, 1.0, 1e-4);
    // and one pass of them all is cut short: the budget is needed
    if (ctx->info().renderer.find("llvmpipe") != std::string::npos) {
        EXPECT_LT(ratio_of_copies(s, 1024, 1024), 0.99);
    }
}

// Before m was compiled into the xu program (HS_XU_M) one pass of 128 lights was cut short on llvmpipe
// (the quadrature's, the fits' and the Newton loops counted against the limit). With those loops unrolled
// or tabulated, a light costs one iteration of the light loop, and one pass of 128 lights adds up; the
// reference's limit is still real (ShadowedReferenceDirectionsAddUp). (Skipped on other drivers.)
TEST_F(LoopBudget, OnePassOfManyLightsIsCutShortOnLlvmpipe) {
    if (ctx->info().renderer.find("llvmpipe") == std::string::npos)
        GTEST_SKIP() << "not llvmpipe: " << ctx->info().renderer;
    double r = ratio_of_copies(settings, 128, 128);
    std::printf("[ budget   ] 128 lights in one pass on llvmpipe: ratio %.4f\n", r);
    EXPECT_NEAR(r, 1.0, 1e-4); // was EXPECT_LT(r, 0.9) with the loops counted
}

} // namespace
} // namespace hairshade
