// Per-point modifiers: root-to-tip gradients, layer products, the value along a segment, paint files, the
// brush's dabs (falloff, strength, erase, root-to-tip mask), and the scene's hair.gradient / melanin / dye keys.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "brush.h"
#include "hair/melanin.h"
#include "hair/point_modifiers.h"
#include "hair/procedural.h"
#include "input_error.h"
#include "scene/scene.h"

namespace hairshade {
namespace {

namespace fs = std::filesystem;

// three strands of five points each
StrandSet three_strands() {
    StrandSet h;
    h.strand_start = {0};
    for (int s = 0; s < 3; ++s) {
        for (int i = 0; i < 5; ++i) {
            h.points.push_back(glm::vec3(float(s), -float(i), 0.0f));
            h.radius.push_back(0.02f);
        }
        h.strand_start.push_back(uint32_t(h.points.size()));
    }
    finalize_strands(h, "test");
    return h;
}

TEST(PointModifiers, GradientRunsFromOneAtTheRootToTheFactorAtTheTip) {
    StrandSet h = three_strands();
    EXPECT_TRUE(gradient_modifiers(h, StrandGradient{}).empty()) << "the identity adds no layer";
    StrandGradient g;
    g.melanin = 0.25f;
    g.beta_R = 4.0f;
    std::vector<glm::vec4> m = gradient_modifiers(h, g);
    ASSERT_EQ(m.size(), 15u);
    EXPECT_EQ(m[5], glm::vec4(1.0f)) << "root";
    EXPECT_FLOAT_EQ(m[9].x, 0.25f) << "tip";
    EXPECT_FLOAT_EQ(m[9].w, 4.0f);
    EXPECT_NEAR(m[7].x, 0.5f, 1e-6f) << "half way: geometric";
    EXPECT_NEAR(m[7].w, 2.0f, 1e-6f);
    g.start = 0.5f;
    m = gradient_modifiers(h, g);
    EXPECT_EQ(m[6], glm::vec4(1.0f)) << "before the start";
    EXPECT_EQ(m[7], glm::vec4(1.0f)) << "at the start";
    EXPECT_NEAR(m[8].x, 0.5f, 1e-6f);
    g.start = 0.99f;
    EXPECT_THROW(gradient_modifiers(h, g), InputError);
}

TEST(PointModifiers, AlongASegmentInterpolatesAndIsExactlyTheStrandsWhereUnpainted) {
    StrandSet h = three_strands();
    h.modifiers[1] = glm::vec4(2.0f, 2.0f, 2.0f, 0.5f);
    EXPECT_EQ(modifiers_along(h, 1, 6, 0.37f), h.modifiers[1]) << "no point layer";
    h.point_modifiers.assign(15, glm::vec4(1.0f));
    EXPECT_EQ(modifiers_along(h, 1, 6, 0.37f), h.modifiers[1]) << "unpainted points: exactly 1";
    h.point_modifiers[7] = glm::vec4(3.0f, 3.0f, 3.0f, 1.0f);
    EXPECT_FLOAT_EQ(modifiers_along(h, 1, 6, 0.0f).x, 2.0f);
    EXPECT_FLOAT_EQ(modifiers_along(h, 1, 6, 0.5f).x, 4.0f); // 2 x (1 + 2 x 0.5)
    EXPECT_FLOAT_EQ(modifiers_along(h, 1, 6, 1.0f).x, 6.0f);
    EXPECT_FLOAT_EQ(modifiers_along(h, 1, 9, 0.5f).x, 2.0f) << "the last point has no next one";
    std::vector<glm::vec4> a(15, glm::vec4(2.0f)), b(15, glm::vec4(0.5f, 1.0f, 3.0f, 1.0f));
    std::vector<glm::vec4> c = combine_point_modifiers(a, b);
    EXPECT_EQ(c[4], glm::vec4(1.0f, 2.0f, 6.0f, 2.0f));
    EXPECT_EQ(combine_point_modifiers({}, b), b);
    EXPECT_TRUE(combine_point_modifiers({}, {}).empty());
}

TEST(PointModifiers, PaintFilesRoundTripBitForBitAndRefuseOtherHair) {
    StrandSet h = three_strands();
    std::vector<glm::vec4> paint(15, glm::vec4(1.0f));
    paint[3] = glm::vec4(0.123456789f, 7.0f, 1e-3f, 2.5f);
    paint[11] = glm::vec4(1.0f, 1.0f, 1.0f, 0.3f);
    const fs::path dir = fs::temp_directory_path() / ("hs_paint_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string file = (dir / "p.paint").string();
    save_paint_file(file, paint, h.strand_count());
    EXPECT_EQ(fs::file_size(file), 20u + 2u * 20u) << "only the painted points";
    std::vector<glm::vec4> back = load_paint_file(file, h);
    ASSERT_EQ(back.size(), paint.size());
    for (size_t i = 0; i < paint.size(); ++i) EXPECT_EQ(back[i], paint[i]) << i;
    StrandSet other = three_strands();
    other.points.pop_back(), other.radius.pop_back(), other.strand_start.back() -= 1;
    EXPECT_THROW(load_paint_file(file, other), InputError);
    std::ofstream(dir / "bad.paint") << "not paint at all, no";
    EXPECT_THROW(load_paint_file((dir / "bad.paint").string(), h), InputError);
    EXPECT_THROW(load_paint_file((dir / "missing.paint").string(), h), InputError);
    save_paint_file(file, std::vector<glm::vec4>(15, glm::vec4(1.0f)), 3);
    EXPECT_TRUE(load_paint_file(file, h).empty()) << "nothing painted";
    fs::remove_all(dir);
}

TEST(Brush, FalloffIsOneInsideThenFadesToZeroAtTheRim) {
    EXPECT_EQ(brush_falloff(0.0f, 0.5f), 1.0f);
    EXPECT_EQ(brush_falloff(0.5f, 0.5f), 1.0f);
    EXPECT_NEAR(brush_falloff(0.75f, 0.5f), 0.5f, 1e-6f);
    EXPECT_EQ(brush_falloff(1.0f, 0.5f), 0.0f);
    EXPECT_EQ(brush_falloff(0.99f, 0.0f), 1.0f) << "a hard brush";
    EXPECT_LT(brush_falloff(0.1f, 1.0f), 1.0f) << "all falloff";
}

TEST(Brush, ADabPaintsThePointsNextToItsSamplesOnly) {
    StrandSet h = three_strands();
    std::vector<glm::vec4> paint(15, glm::vec4(1.0f));
    Brush b;
    b.sigma_a_scale = glm::vec3(4.0f);
    b.beta_R_scale = 2.0f;
    b.falloff = 0.0f;
    // a sample at point 2 of strand 1, at the centre
    EXPECT_EQ(apply_dab(paint, h, {{1, 2.0f, 0.0f}}, 10.0f, b), 1u);
    EXPECT_EQ(paint[7], glm::vec4(4.0f, 4.0f, 4.0f, 2.0f)) << "full strength: the brush's values exactly";
    for (size_t i : {0, 4, 5, 6, 8, 9, 10, 14}) EXPECT_EQ(paint[i], glm::vec4(1.0f)) << i;
    // a sample a quarter of the way from point 2 to 3 of strand 2 paints both at half strength: point 2
    // fully (the sample is in its half of the segment), point 3 by nearness (2 x 0.25)
    b.strength = 0.5f;
    EXPECT_EQ(apply_dab(paint, h, {{2, 2.25f, 0.0f}}, 10.0f, b), 2u);
    EXPECT_NEAR(paint[12].x, std::pow(4.0f, 0.5f), 1e-5f);
    EXPECT_NEAR(paint[13].x, std::pow(4.0f, 0.5f * 0.5f), 1e-5f);
    // outside the radius nothing; falloff fades
    EXPECT_EQ(apply_dab(paint, h, {{0, 1.0f, 10.5f}}, 10.0f, b), 0u);
    b.strength = 1.0f, b.falloff = 0.5f;
    apply_dab(paint, h, {{0, 1.0f, 7.5f}}, 10.0f, b);
    EXPECT_NEAR(paint[1].x, std::pow(4.0f, 0.5f), 1e-5f) << "half way down the falloff: half the effect in log";
    // erase: back to exactly 1
    Brush e;
    e.erase = true;
    e.falloff = 0.0f;
    apply_dab(paint, h, {{1, 2.0f, 0.0f}}, 10.0f, e);
    EXPECT_EQ(paint[7], glm::vec4(1.0f));
    // a strand past the hair's is ignored
    EXPECT_EQ(apply_dab(paint, h, {{7, 1.0f, 0.0f}}, 10.0f, b), 0u);
}

TEST(Brush, TheRootToTipMaskKeepsTheOtherPartUnpainted) {
    StrandSet h = three_strands();
    std::vector<glm::vec4> paint(15, glm::vec4(1.0f));
    Brush b;
    b.falloff = 0.0f;
    b.mask_from = 0.6f; // only tips: points 3 and 4 (0.75, 1.0)
    std::vector<PickedSample> along;
    for (float p = 0.0f; p <= 4.0f; p += 0.5f) along.push_back({0, p, 0.0f});
    EXPECT_EQ(apply_dab(paint, h, along, 10.0f, b), 2u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(paint[size_t(i)], glm::vec4(1.0f)) << i;
    EXPECT_NE(paint[3], glm::vec4(1.0f));
    EXPECT_NE(paint[4], glm::vec4(1.0f));
    b.mask_from = 0.0f, b.mask_to = 0.3f; // only roots: points 0 and 1
    std::fill(paint.begin(), paint.end(), glm::vec4(1.0f));
    EXPECT_EQ(apply_dab(paint, h, along, 10.0f, b), 2u);
    EXPECT_NE(paint[1], glm::vec4(1.0f));
    EXPECT_EQ(paint[2], glm::vec4(1.0f));
    b.mask_to = 0.0f;
    EXPECT_THROW(validate_brush(b), InputError);
}

// A small scene with preset lights (no fit): the hair keys of issue 15.
Scene small_scene(const std::string& hair_extra, const std::string& params = R"({"sigma_a": [0.54, 0.91, 1.78]})") {
    std::string text = R"({"hair": {"procedural": {"style": "straight", "strands": 20, "segments": 6})" + hair_extra +
                       R"(}, "lights": {"preset": "studio", "count": 2}, "params": )" + params + "}";
    return build_scene(nlohmann::json::parse(text), ".");
}

TEST(SceneHairColour, GradientMelaninAndDyeKeys) {
    Scene plain = small_scene("");
    EXPECT_TRUE(plain.hair.point_modifiers.empty());
    EXPECT_TRUE(plain.hair_gradient.empty());
    Scene graded = small_scene(R"(, "gradient": {"melanin": 0.2, "beta_R": 2})");
    ASSERT_EQ(graded.hair.point_modifiers.size(), graded.hair.points.size());
    uint32_t tip = graded.hair.strand_start[1] - 1;
    EXPECT_FLOAT_EQ(graded.hair.point_modifiers[tip].x, 0.2f);
    EXPECT_FLOAT_EQ(graded.hair.point_modifiers[tip].w, 2.0f);
    EXPECT_EQ(graded.hair.point_modifiers[0], glm::vec4(1.0f));
    EXPECT_THROW(small_scene(R"(, "gradient": {"melanin": 0})"), InputError);
    EXPECT_THROW(small_scene(R"(, "gradient": {"tip": 2})"), InputError);
    // hair.melanin replaces params.sigma_a (with a warning); pheomelanin reddens: more absorption in blue and
    // green relative to red than eumelanin alone
    Scene red = small_scene(R"(, "melanin": {"eumelanin": 0.5, "pheomelanin": 2})");
    std::array<double, 3> expect = sigma_a_from_melanin({0.5, 2.0});
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(red.params.sigma_a[size_t(c)], expect[size_t(c)]);
    EXPECT_FALSE(red.warnings.empty());
    EXPECT_NEAR(red.params.sigma_a[0], 0.5 * 0.419 + 2.0 * 0.187, 1e-12);
    // a dye adds its absorption
    Scene dyed = small_scene(R"(, "dye": [0, 0.5, 1])");
    EXPECT_DOUBLE_EQ(dyed.params.sigma_a[0], 0.54);
    EXPECT_DOUBLE_EQ(dyed.params.sigma_a[1], 0.91 + double(0.5f));
    EXPECT_DOUBLE_EQ(dyed.params.sigma_a[2], 1.78 + 1.0);
    EXPECT_THROW(small_scene(R"(, "dye": [0, -1, 0])"), InputError);
    EXPECT_THROW(small_scene(R"(, "melanin": {"red": 1})"), InputError);
    EXPECT_THROW(small_scene(R"(, "paint": "missing.paint")"), InputError);
}

} // namespace
} // namespace hairshade
