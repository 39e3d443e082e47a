// The editor's hair options: read from and written to the hair JSON, the written keys accepted by the scene.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "hair_options.h"
#include "scene/scene.h"

namespace hairshade {
namespace {

TEST(HairOptions, RoundTripThroughTheHairJson) {
    HairOptions o;
    o.up_axis = 1;
    o.placement = 1;
    o.rotation_deg[1] = 90.0f;
    o.offset[2] = -3.0f;
    o.scale = 0.1f;
    o.thickness = 0.04f;
    o.children = 4;
    o.clump = 0.5f;
    o.child_seed = 7;
    o.variation_beta_R = 0.3f;
    o.variation_seed = 4;
    nlohmann::json j = with_hair_options({{"file", "x.hair"}, {"radius", 0.1}}, o);
    EXPECT_EQ(j["up_axis"], "z");
    EXPECT_EQ(j["placement"], "none");
    EXPECT_FALSE(j.contains("radius")) << "the thickness replaces it";
    EXPECT_EQ(j["children"]["count"], 4);
    HairOptions back = hair_options_of(j);
    EXPECT_EQ(back.up_axis, 1);
    EXPECT_EQ(back.placement, 1);
    EXPECT_FLOAT_EQ(back.rotation_deg[1], 90.0f);
    EXPECT_FLOAT_EQ(back.offset[2], -3.0f);
    EXPECT_FLOAT_EQ(back.scale, 0.1f);
    EXPECT_FLOAT_EQ(back.thickness, 0.04f);
    EXPECT_FLOAT_EQ(back.clump, 0.5f);
    EXPECT_EQ(back.child_seed, 7);
    EXPECT_FLOAT_EQ(back.variation_beta_R, 0.3f);
    EXPECT_FLOAT_EQ(back.variation_melanin, 0.0f);
    EXPECT_EQ(back.variation_seed, 4);
    // defaults write nothing; procedural hair gets the children only
    nlohmann::json plain = with_hair_options({{"file", "x.hair"}, {"children", {{"count", 2}}}}, HairOptions{});
    EXPECT_EQ(plain, nlohmann::json({{"file", "x.hair"}}));
    nlohmann::json procedural = with_hair_options({{"procedural", {{"strands", 30}, {"segments", 6}}}}, o);
    EXPECT_FALSE(procedural.contains("up_axis"));
    EXPECT_TRUE(procedural.contains("children"));
    Scene s = build_scene({{"hair", procedural}, {"lights", {{"preset", "studio"}, {"count", 1}}}}, "");
    EXPECT_EQ(s.hair.strand_count(), 30u * 5u);
    EXPECT_NE(s.hair.modifiers[0].w, s.hair.modifiers[1].w) << "the variation applied";
}

TEST(HairOptions, TheSeatingTheyWriteIsTheScenes) {
    HairOptions o;
    o.up_axis = 1;
    nlohmann::json hair =
        with_hair_options({{"file", std::string(HAIRSHADE_SOURCE_DIR) + "/data/hair/straight_zup.hair"}}, o);
    Scene s = build_scene({{"hair", hair}, {"lights", {{"preset", "studio"}, {"count", 1}}}}, "");
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
    EXPECT_LT(bounds_of(s.hair).max.y, 20.0f) << "seated on the head, not 1500 up";
}

} // namespace
} // namespace hairshade
