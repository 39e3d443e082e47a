// The head in rendered frames (EGL or OSMesa, llvmpipe): it hides the hair behind it, is shaded as the CPU
// mirror's Lambertian sum by every method, is never picked, shadows the hair, and head.enabled false gives
// the image of a renderer that never had one.
#include <gtest/gtest.h>

#include <memory>

#include "glsl_mirror.h"
#include "gpu/gl_context.h"
#include "hair/head.h"
#include "hair/procedural.h"
#include "image/env_sampling.h"
#include "render/hair_renderer.h"
#include "render/self_shadowing.h"
#include "scene/scene.h"
#include "scene/scene_upload.h"

namespace hairshade {
namespace {

double luminance(const Image& im, int x, int y) {
    return double(sl::hs_luminance(glm::vec3(im.at(x, y, 0), im.at(x, y, 1), im.at(x, y, 2))));
}

double window_luminance(const Image& im, int cx, int cy, int half) {
    double sum = 0.0;
    for (int y = cy - half; y <= cy + half; ++y)
        for (int x = cx - half; x <= cx + half; ++x) sum += luminance(im, x, y);
    return sum / double((2 * half + 1) * (2 * half + 1));
}

// A sheet of strands in the plane z = 0 (x, y in [-5, 5]) and a head, a sphere of radius 2 at z = 3, in
// front of it as the camera on +z sees them.
class HeadFrames : public ::testing::Test {
protected:
    void SetUp() override {
        ctx = create_headless_context(Backend::Auto);
        renderer = std::make_unique<HairRenderer>();
        ProceduralHair spec;
        spec.style = "sheet", spec.strands = 400, spec.segments = 10, spec.radius = 0.02f;
        hair = generate_hair(spec);
        head = ellipsoid_mesh(Ellipsoid{glm::vec3(0.0f, 0.0f, 3.0f), glm::vec3(2.0f)});
        renderer->set_hair(hair);
        renderer->set_params(FiberParams{});
        settings.width = settings.height = 64;
        settings.background = false;
        camera.yaw_deg = 0.0f, camera.pitch_deg = 0.0f;
        frame_bounds(camera, bounds_of(hair), 1.0f);
    }
    Image render(const RenderSettings& s) {
        renderer->render(camera, s);
        return renderer->read_linear();
    }
    std::unique_ptr<GlContext> ctx;
    std::unique_ptr<HairRenderer> renderer;
    StrandSet hair;
    HeadMesh head;
    RenderSettings settings;
    Camera camera;
};

TEST_F(HeadFrames, HidesTheHairBehindItAndIsShadedByEveryMethod) {
    std::vector<SrbfLight> lights = studio_lights(5);
    renderer->set_lights(lights);
    renderer->set_reference_directions(
        cube_directions([&](const glm::vec3& w) { return srbf_radiance(lights, w); }, 6 * 16 * 16));
    Image without = render(settings);
    EXPECT_FALSE(renderer->strands_in_disc(32.0f, 32.0f, 2.0f).empty()); // the sheet's strands, picked
    renderer->set_head(head);
    Image with = render(settings);
    EXPECT_TRUE(renderer->strands_in_disc(32.0f, 32.0f, 2.0f).empty()); // the head is never picked

    // the pixel at the centre sees the head's point nearest the camera, normal +z: the mirror's Lambertian sum
    glm::vec3 expected(0.0f);
    for (const SrbfLight& l : lights)
        expected += l.L * sl::hs_srbf_cosine(glm::dot(glm::vec3(0.0f, 0.0f, 1.0f), l.xi), l.lambda);
    expected *= head.albedo / 3.14159265f;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(with.at(32, 32, c) / expected[c], 1.0f, 0.02f) << c;
    EXPECT_GT(std::abs(without.at(32, 32, 1) - with.at(32, 32, 1)), 0.05f * expected[1]); // it was hair there
    // beyond the head's outline, the sheet as before
    for (int c = 0; c < 3; ++c) EXPECT_EQ(without.at(4, 32, c), with.at(4, 32, c));

    // table shades the head by xu's sum; the reference by the cube map's directions (the exact version)
    RenderSettings table = settings, reference = settings;
    table.method = ShadingMethod::Table;
    reference.method = ShadingMethod::Reference;
    Image by_table = render(table), by_reference = render(reference);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(by_table.at(32, 32, c), with.at(32, 32, c), 1e-5f * expected[c] + 1e-7f) << c;
        EXPECT_NEAR(by_reference.at(32, 32, c) / with.at(32, 32, c), 1.0f, 0.02f) << c;
    }
    // an empty mesh removes it
    renderer->set_head(HeadMesh{});
    Image removed = render(settings);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(removed.at(32, 32, c), without.at(32, 32, c));
}

TEST_F(HeadFrames, ShadowsTheHairBehindIt) {
    // one light from +z, the head between it and the sheet; the camera on -z looks through the sheet
    std::vector<SrbfLight> lights = {SrbfLight{glm::vec3(0.0f, 0.0f, 1.0f), 0.2f, glm::vec3(20.0f)}};
    renderer->set_lights(lights);
    camera.yaw_deg = 180.0f;
    frame_bounds(camera, bounds_of(hair), 1.0f);
    ShadowOptions options;
    options.enabled = true;
    RenderSettings s = settings;
    s.shadows = true;
    SelfShadowing hair_only, with_head;
    hair_only.update(hair, lights, options);
    renderer->set_shadowing(&hair_only.volume(), &hair_only.grid(), options.extinction);
    Image unshadowed = render(s);
    with_head.update(hair, lights, options, {}, &head);
    ASSERT_TRUE(with_head.volume().has_head);
    renderer->set_head(head);
    renderer->set_shadowing(&with_head.volume(), &with_head.grid(), options.extinction);
    Image shadowed = render(s);
    double centre_before = window_luminance(unshadowed, 32, 32, 3),
           centre_after = window_luminance(shadowed, 32, 32, 3);
    ASSERT_GT(centre_before, 0.0);
    EXPECT_LT(centre_after / centre_before, 0.2); // in the head's shadow
    // at the sheet's sides, outside the shadow (softened by the light's cone and the coarse transmittance grid):
    // about as before
    for (int x : {5, 58}) {
        double before = window_luminance(unshadowed, x, 32, 2), after = window_luminance(shadowed, x, 32, 2);
        ASSERT_GT(before, 0.0) << x;
        EXPECT_NEAR(after / before, 1.0, 0.1) << x;
    }
}

TEST_F(HeadFrames, IsNotShadowedByItsOwnOpaqueVoxels) {
    // one light from +z on the head's face towards the camera: nothing between them, so with self-shadowing on
    // (the head opaque in the volume) its lit side must stay as bright as without
    std::vector<SrbfLight> lights = {SrbfLight{glm::vec3(0.0f, 0.0f, 1.0f), 0.3f, glm::vec3(5.0f)}};
    renderer->set_lights(lights);
    renderer->set_reference_directions(
        cube_directions([&](const glm::vec3& w) { return srbf_radiance(lights, w); }, 6 * 8 * 8));
    renderer->set_head(head);
    ShadowOptions options;
    options.enabled = true;
    SelfShadowing shadowing;
    shadowing.update(hair, lights, options, {}, &head);
    renderer->set_shadowing(&shadowing.volume(), &shadowing.grid(), options.extinction);
    for (ShadingMethod m : {ShadingMethod::Xu, ShadingMethod::Reference}) {
        SCOPED_TRACE(int(m));
        RenderSettings s = settings;
        s.method = m;
        Image unshadowed = render(s);
        s.shadows = true;
        Image shadowed = render(s);
        double before = window_luminance(unshadowed, 32, 32, 2), after = window_luminance(shadowed, 32, 32, 2);
        ASSERT_GT(before, 0.0);
        EXPECT_NEAR(after / before, 1.0, 0.03);
    }
}

// The scene of tests' small head: the procedural head style, self-shadowed, under three studio lights.
nlohmann::json small_scene() {
    return nlohmann::json{
        {"hair", {{"procedural", {{"style", "head"}, {"strands", 400}, {"segments", 10}, {"radius", 0.03}}}}},
        {"lights", {{"preset", "studio"}, {"count", 3}}},
        {"shadows", {{"enabled", true}}},
        {"render", {{"width", 48}, {"height", 48}}}};
}

TEST(HeadScene, DisabledGivesTheImageOfARendererWithoutOne) {
    std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
    nlohmann::json j = small_scene();
    apply_override(j, "head.enabled=false");
    Scene off = build_scene(j, "");
    ASSERT_TRUE(off.head.empty());
    auto render_scene = [](const Scene& s, bool upload_head) {
        HairRenderer r;
        if (upload_head) {
            upload_scene(r, s); // hair, head, lights, parameters, background
        } else {                // what a renderer got before heads: no set_head at all
            r.set_hair(s.hair);
            r.set_lights(s.lights);
            r.set_params(s.params);
            r.set_environment(environment_background(s));
        }
        SelfShadowing shadowing;
        shadowing.update(s.hair, s.lights, s.shadows, {}, upload_head ? &s.head : nullptr);
        r.set_shadowing(&shadowing.volume(), &shadowing.grid(), s.shadows.extinction);
        r.render(s.camera, s.render);
        return r.read_linear();
    };
    Image old_image = render_scene(off, false), disabled = render_scene(off, true);
    size_t differing = 0;
    for (size_t i = 0; i < old_image.pixels.size(); ++i) differing += old_image.pixels[i] != disabled.pixels[i];
    EXPECT_EQ(differing, 0u);
    Scene on = build_scene(small_scene(), "");
    ASSERT_FALSE(on.head.empty());
    Image with_head = render_scene(on, true);
    differing = 0;
    for (size_t i = 0; i < old_image.pixels.size(); ++i) differing += old_image.pixels[i] != with_head.pixels[i];
    EXPECT_GT(differing, old_image.pixels.size() / 20); // the head shows and shadows
}

} // namespace
} // namespace hairshade
