// Seating hair files: up axis, rotation, automatic placement on the head, offset, thickness, unit warnings, bad values.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "hair/seating.h"
#include "input_error.h"
#include "scene/scene.h"

namespace hairshade {
namespace {

const std::string kData = std::string(HAIRSHADE_SOURCE_DIR) + "/data/hair/";
const Ellipsoid kHead{glm::vec3(0.0f), glm::vec3(9.0f)}; // the default head's scalp

Scene build(const std::string& hair, const std::string& head = "{}") {
    nlohmann::json j = nlohmann::json::parse(R"({"hair": )" + hair + R"(, "head": )" + head +
                                             R"(, "lights": {"preset": "studio", "count": 2}})");
    return build_scene(j, kData);
}

std::string error_of(const std::string& hair) {
    try {
        build(hair);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

bool warned(const Scene& s, const std::string& what) {
    for (const std::string& w : s.warnings)
        if (w.find(what) != std::string::npos) return true;
    return false;
}

// The largest distance of a root from the sphere of radius 9 at the origin.
float worst_root_off_head(const StrandSet& hair) {
    float worst = 0.0f;
    for (size_t k = 0; k < hair.strand_count(); ++k)
        worst = std::max(worst, std::abs(glm::length(hair.points[hair.strand_start[k]]) - 9.0f));
    return worst;
}

TEST(Seating, BundledCurlySitsAsItIs) {
    Scene placed = build(R"({"file": "curly.hair"})");
    Scene as_is = build(R"({"file": "curly.hair", "placement": "none"})");
    ASSERT_EQ(placed.hair.points.size(), as_is.hair.points.size());
    float worst = 0.0f;
    for (size_t i = 0; i < placed.hair.points.size(); ++i)
        worst = std::max(worst, glm::length(placed.hair.points[i] - as_is.hair.points[i]));
    EXPECT_LT(worst, 0.05f) << "the automatic placement should leave the bundled hair where it is";
    EXPECT_LT(worst_root_off_head(placed.hair), 0.01f);
    EXPECT_NEAR(placed.hair.radius[0], 0.02f, 1e-4f);
    EXPECT_TRUE(placed.warnings.empty()) << placed.warnings.front();
}

TEST(Seating, ZUpFileSeatsOnTheHead) {
    // data/hair/straight_zup.hair: procedural straight, z-up, 10x the head's units, 1500 up, thickness 1.0
    Scene s = build(R"({"file": "straight_zup.hair", "up_axis": "z"})");
    EXPECT_LT(worst_root_off_head(s.hair), 0.05f) << "the roots land on the default head";
    float top_root = -1e9f;
    for (size_t k = 0; k < s.hair.strand_count(); ++k)
        top_root = std::max(top_root, s.hair.points[s.hair.strand_start[k]].y);
    EXPECT_GT(top_root, 8.0f) << "the crown on top (+y)";
    EXPECT_LT(top_root, 9.05f);
    EXPECT_LT(bounds_of(s.hair).min.y, -10.0f) << "the strands fall down -y";
    EXPECT_NEAR(s.hair.radius[0], 0.05f, 1e-3f) << "a file thickness of 1.0 at a tenth";
    EXPECT_FALSE(s.head.positions.empty()) << "a head fitted to the seated roots";
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
    // the same file with the default y up: seated on its side, and a warning naming hair.up_axis
    Scene side = build(R"({"file": "straight_zup.hair"})");
    EXPECT_TRUE(warned(side, "hair.up_axis z"));
    EXPECT_LT(bounds_of(side.hair).min.z, -10.0f) << "lying along -z";
}

TEST(Seating, NonePlacementWarnsOfUnitsAndScaleFixesIt) {
    Scene s = build(R"({"file": "straight_zup.hair", "up_axis": "z", "placement": "none"})");
    EXPECT_GT(bounds_of(s.hair).min.y, 1000.0f) << "as the file gives it, turned to y up: 1500 up";
    EXPECT_TRUE(warned(s, "hair.scale")) << "200 units of hair over a head of radius 9";
    Scene fixed = build(R"({"file": "straight_zup.hair", "up_axis": "z", "placement": "none", "scale": 0.1,
                            "offset": [0, -150, 0]})");
    EXPECT_LT(worst_root_off_head(fixed.hair), 0.05f) << "scale 0.1 and an offset seat it by hand";
    EXPECT_FALSE(warned(fixed, "hair.scale"));
}

TEST(Seating, AutoSeatsOnAHeadFilesBox) {
    // tests/data/head_lowpoly.obj spans (-1, -1.2, -1) .. (1, 1.2, 1): the roots go onto that box's ellipsoid
    const std::string obj = std::string(HAIRSHADE_SOURCE_DIR) + "/tests/data/head_lowpoly.obj";
    Scene s = build(R"({"file": "straight_zup.hair", "up_axis": "z"})", R"({"file": ")" + obj + R"("})");
    float worst = 0.0f;
    for (size_t k = 0; k < s.hair.strand_count(); ++k) {
        glm::vec3 q = s.hair.points[s.hair.strand_start[k]] / glm::vec3(1.0f, 1.2f, 1.0f);
        worst = std::max(worst, std::abs(glm::length(q) - 1.0f));
    }
    EXPECT_LT(worst, 0.12f) << "one uniform scale onto a 1 x 1.2 x 1 ellipsoid: within its aspect";
    EXPECT_NEAR(s.hair.radius[0], 0.05f * std::cbrt(1.2f) / 9.0f, 1e-3f);
    EXPECT_LT(bounds_of(s.hair).radius(), 5.0f);
}

TEST(Seating, ThickFibresWarnAndThicknessOverrides) {
    Scene thick = build(R"({"file": "straight_zup.hair", "up_axis": "z", "scale": 10})");
    EXPECT_NEAR(thick.hair.radius[0], 0.5f, 1e-2f)
        << "hair.scale multiplies the fit about the head's centre, the radii with it";
    Scene fine = build(R"({"file": "straight_zup.hair", "up_axis": "z", "thickness": 0.04})");
    for (float r : fine.hair.radius) {
        EXPECT_FLOAT_EQ(r, 0.02f);
    }
    StrandSet ball = build(R"({"file": "guides.hair"})").hair;
    for (float& r : ball.radius) r = 1.0f;
    HairSeating seating;
    std::vector<std::string> w = seating_warnings(ball, seating, SeatingResult{true}, kHead, mean_growth(ball));
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("too thick"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find("hair.thickness"), std::string::npos) << w[0];
}

TEST(Seating, RotationTurnsAboutTheOrigin) {
    StrandSet line;
    line.points = {glm::vec3(1, 0, 0), glm::vec3(1, -1, 0)};
    line.strand_start = {0, 2};
    line.radius = {0.01f, 0.01f};
    finalize_strands(line, "line");
    HairSeating s;
    s.placement = Placement::None;
    s.rotation_deg = glm::vec3(0, 90, 0); // +x to -z about y
    s.offset = glm::vec3(0, 2, 0);
    std::vector<std::string> warnings;
    StrandSet turned = line;
    seat_hair(turned, s, kHead, warnings);
    EXPECT_NEAR(turned.points[0].x, 0.0f, 1e-6f);
    EXPECT_NEAR(turned.points[0].y, 2.0f, 1e-6f);
    EXPECT_NEAR(turned.points[0].z, -1.0f, 1e-6f);
    s.rotation_deg = glm::vec3(90, 0, 90); // x first: (1, -1, 0) -> (1, 0, -1); then z: -> (0, 1, -1)
    s.offset = glm::vec3(0.0f);
    turned = line;
    seat_hair(turned, s, kHead, warnings);
    EXPECT_NEAR(turned.points[1].x, 0.0f, 1e-6f);
    EXPECT_NEAR(turned.points[1].y, 1.0f, 1e-6f);
    EXPECT_NEAR(turned.points[1].z, -1.0f, 1e-6f);
    s.rotation_deg = glm::vec3(0.0f);
    s.up_axis = UpAxis::Z; // z up: (x, y, z) -> (x, z, -y)
    turned = line;
    seat_hair(turned, s, kHead, warnings);
    EXPECT_NEAR(turned.points[1].y, 0.0f, 1e-6f);
    EXPECT_NEAR(turned.points[1].z, 1.0f, 1e-6f);
}

TEST(Seating, AutoWithTooFewRootsKeepsTheFileAndSaysSo) {
    StrandSet line;
    line.points = {glm::vec3(1, 0, 0), glm::vec3(1, -1, 0)};
    line.strand_start = {0, 2};
    line.radius = {0.01f, 0.01f};
    finalize_strands(line, "line");
    HairSeating s;
    s.scale = 2.0f;
    std::vector<std::string> warnings;
    SeatingResult r = seat_hair(line, s, kHead, warnings);
    EXPECT_FALSE(r.auto_placed);
    EXPECT_EQ(line.points[1], glm::vec3(2, -2, 0));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("hair.placement none"), std::string::npos);
}

TEST(Seating, BadValuesAreInputErrors) {
    EXPECT_NE(error_of(R"({"file": "curly.hair", "up_axis": "x"})").find("hair.up_axis"), std::string::npos);
    EXPECT_NE(error_of(R"({"file": "curly.hair", "placement": "head"})").find("hair.placement"), std::string::npos);
    EXPECT_NE(error_of(R"({"file": "curly.hair", "scale": 0})").find("hair.scale"), std::string::npos);
    EXPECT_NE(error_of(R"({"file": "curly.hair", "rotation": [0, 1]})").find("hair.rotation"), std::string::npos);
    EXPECT_NE(error_of(R"({"file": "curly.hair", "offset": "up"})").find("hair.offset"), std::string::npos);
    EXPECT_NE(error_of(R"({"file": "curly.hair", "thickness": 0})").find("hair.thickness"), std::string::npos);
    EXPECT_NE(error_of(R"({"file": "curly.hair", "thickness": 0.1, "radius": 0.1})").find("not both"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"procedural": {}, "up_axis": "z"})").find("applies to hair.file"), std::string::npos);
    HairSeating nan;
    nan.scale = std::nanf("");
    EXPECT_THROW(check_seating(nan), InputError);
    nan = HairSeating{};
    nan.rotation_deg.y = std::nanf("");
    EXPECT_THROW(check_seating(nan), InputError);
    nan = HairSeating{};
    nan.offset.x = INFINITY;
    EXPECT_THROW(check_seating(nan), InputError);
}

TEST(Seating, OverridesReachTheHairKeys) {
    nlohmann::json j = nlohmann::json::parse(R"({"hair": {"file": "curly.hair"}})");
    apply_override(j, "hair.up_axis=z");
    apply_override(j, "hair.rotation=0,90,0");
    apply_override(j, "hair.offset=1,2,3");
    apply_override(j, "hair.placement=none");
    apply_override(j, "hair.thickness=0.04");
    apply_override(j, "hair.children.count=3");
    EXPECT_EQ(j["hair"]["up_axis"], "z");
    EXPECT_EQ(j["hair"]["rotation"][1], 90.0);
    EXPECT_EQ(j["hair"]["offset"][2], 3.0);
    EXPECT_EQ(j["hair"]["placement"], "none");
    EXPECT_EQ(j["hair"]["children"]["count"], 3);
    EXPECT_THROW(apply_override(j, "hair.children.colour=1"), InputError);
}

} // namespace
} // namespace hairshade
