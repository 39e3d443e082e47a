// Per-strand variation of melanin and beta_R: factors in range, deterministic for a seed, independent per strand, keys checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "hair/procedural.h"
#include "hair/variation.h"
#include "input_error.h"
#include "scene/scene.h"

namespace hairshade {
namespace {

StrandSet small_hair() {
    ProceduralHair spec;
    spec.strands = 2000;
    spec.segments = 4;
    return generate_hair(spec);
}

TEST(Variation, FactorsSpreadOverTheirRangeAndKeepTheMean) {
    StrandSet h = small_hair();
    StrandVariation v;
    v.melanin = 0.4f;
    v.beta_R = 0.2f;
    apply_variation(h, v);
    float lo = 2.0f, hi = 0.0f, lo_b = 2.0f, hi_b = 0.0f;
    double mean = 0.0;
    for (const glm::vec4& m : h.modifiers) {
        EXPECT_EQ(m.x, m.y);
        EXPECT_EQ(m.x, m.z);
        lo = std::min(lo, m.x), hi = std::max(hi, m.x), lo_b = std::min(lo_b, m.w), hi_b = std::max(hi_b, m.w);
        mean += double(m.x) / double(h.modifiers.size());
    }
    EXPECT_GE(lo, 0.6f);
    EXPECT_LT(lo, 0.62f);
    EXPECT_LE(hi, 1.4f);
    EXPECT_GT(hi, 1.38f);
    EXPECT_GE(lo_b, 0.8f);
    EXPECT_LE(hi_b, 1.2f);
    EXPECT_GT(hi_b - lo_b, 0.38f);
    EXPECT_NEAR(mean, 1.0, 0.02);
}

TEST(Variation, DeterministicForASeedAndMultipliesPaint) {
    StrandSet a = small_hair(), b = small_hair(), c = small_hair();
    for (glm::vec4& m : b.modifiers) m = glm::vec4(2.0f, 2.0f, 2.0f, 0.5f); // painted
    StrandVariation v;
    v.melanin = 0.3f;
    apply_variation(a, v);
    apply_variation(b, v);
    for (size_t k = 0; k < a.modifiers.size(); ++k) {
        ASSERT_FLOAT_EQ(b.modifiers[k].x, 2.0f * a.modifiers[k].x);
        ASSERT_FLOAT_EQ(b.modifiers[k].w, 0.5f) << "beta_R amount 0: untouched";
    }
    v.seed = 5;
    apply_variation(c, v);
    size_t same = 0;
    for (size_t k = 0; k < a.modifiers.size(); ++k) same += a.modifiers[k] == c.modifiers[k];
    EXPECT_LT(same, a.modifiers.size() / 100);
}

TEST(Variation, SceneKeysAndBadAmounts) {
    nlohmann::json j = nlohmann::json::parse(
        R"({"hair": {"procedural": {"strands": 40, "segments": 4}, "children": {"count": 2},
                     "variation": {"melanin": 0.5, "seed": 3}},
            "lights": {"preset": "studio", "count": 1}})");
    Scene s = build_scene(j, "");
    ASSERT_EQ(s.hair.modifiers.size(), 120u);
    EXPECT_NE(s.hair.modifiers[40].x, s.hair.modifiers[41].x) << "children vary on their own";
    j["hair"]["variation"]["beta_R"] = 1.0;
    EXPECT_THROW(build_scene(j, ""), InputError);
    j["hair"]["variation"] = {{"melanin", -0.1}};
    EXPECT_THROW(build_scene(j, ""), InputError);
    j["hair"]["variation"] = {{"hue", 0.1}};
    EXPECT_THROW(build_scene(j, ""), InputError);
}

} // namespace
} // namespace hairshade
