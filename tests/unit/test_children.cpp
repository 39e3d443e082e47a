// Child strands: count, determinism for a seed, the root disc, clumping at the tip, length variation, bad values, the scene keys.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "hair/children.h"
#include "hair/procedural.h"
#include "input_error.h"
#include "scene/scene.h"

namespace hairshade {
namespace {

StrandSet guides() {
    ProceduralHair spec;
    spec.style = "curly";
    spec.strands = 40;
    spec.segments = 24;
    spec.seed = 3;
    return generate_hair(spec);
}

float arc_length(const StrandSet& s, size_t k) {
    float l = 0.0f;
    for (uint32_t i = s.strand_start[k] + 1; i < s.strand_start[k + 1]; ++i)
        l += glm::length(s.points[i] - s.points[i - 1]);
    return l;
}

TEST(Children, CountAndLayout) {
    StrandSet g = guides();
    ChildStrands c;
    c.count = 5;
    StrandSet h = with_children(g, c);
    EXPECT_EQ(h.strand_count(), g.strand_count() * 6);
    EXPECT_EQ(h.points.size(), g.points.size() * 6);
    EXPECT_EQ(h.radius.size(), h.points.size());
    EXPECT_EQ(h.modifiers.size(), h.strand_count());
    for (size_t i = 0; i < g.points.size(); ++i) {
        ASSERT_EQ(h.points[i], g.points[i]) << "the guides come first, unchanged";
    }
    c.count = 0;
    EXPECT_EQ(with_children(g, c).points, g.points);
}

TEST(Children, DeterministicForASeed) {
    StrandSet g = guides();
    ChildStrands c;
    c.count = 4;
    c.jitter = 0.3f;
    c.length_variation = 0.3f;
    StrandSet a = with_children(g, c), b = with_children(g, c);
    EXPECT_EQ(a.points, b.points);
    c.seed = 2;
    StrandSet other = with_children(g, c);
    size_t differ = 0;
    for (size_t i = g.points.size(); i < a.points.size(); ++i) differ += a.points[i] != other.points[i];
    EXPECT_GT(differ, (a.points.size() - g.points.size()) / 2) << "another seed, other children";
}

TEST(Children, RootsWithinTheRadiusAndSpreadOverIt) {
    StrandSet g = guides();
    ChildStrands c;
    c.count = 32;
    c.radius = 0.4f;
    c.jitter = 1.0f; // drifts along the length only
    StrandSet h = with_children(g, c);
    float farthest = 0.0f;
    for (size_t gi = 0; gi < g.strand_count(); ++gi) {
        glm::vec3 root = g.points[g.strand_start[gi]];
        for (int k = 0; k < c.count; ++k) {
            size_t child = g.strand_count() + gi * size_t(c.count) + size_t(k);
            float d = glm::length(h.points[h.strand_start[child]] - root);
            ASSERT_LE(d, c.radius * 1.0001f) << "guide " << gi << " child " << k;
            farthest = std::max(farthest, d);
        }
    }
    EXPECT_GT(farthest, 0.9f * c.radius) << "the disc is filled to its edge";
}

TEST(Children, FullClumpMeetsTheGuideAtTheTip) {
    StrandSet g = guides();
    ChildStrands c;
    c.count = 8;
    c.radius = 0.5f;
    c.jitter = 0.4f;
    c.clump = 1.0f;
    StrandSet h = with_children(g, c);
    float worst_tip = 0.0f, mid_spread = 0.0f;
    for (size_t gi = 0; gi < g.strand_count(); ++gi) {
        glm::vec3 tip = g.points[g.strand_start[gi + 1] - 1];
        for (int k = 0; k < c.count; ++k) {
            size_t child = g.strand_count() + gi * size_t(c.count) + size_t(k);
            worst_tip = std::max(worst_tip, glm::length(h.points[h.strand_start[child + 1] - 1] - tip));
            uint32_t mid = h.strand_start[child] + (h.strand_start[child + 1] - h.strand_start[child]) / 2;
            mid_spread = std::max(
                mid_spread, glm::length(h.points[mid] - g.points[g.strand_start[gi] + (mid - h.strand_start[child])]));
        }
    }
    EXPECT_LT(worst_tip, 1e-4f);
    EXPECT_GT(mid_spread, 0.1f) << "apart in the middle";
    c.clump = 0.0f;
    StrandSet loose = with_children(g, c);
    size_t child = g.strand_count();
    EXPECT_GT(glm::length(loose.points[loose.strand_start[child + 1] - 1] - g.points[g.strand_start[1] - 1]), 0.05f)
        << "without clumping a child's tip keeps its offset";
}

TEST(Children, LengthVariationShortensChildren) {
    StrandSet g = guides();
    ChildStrands c;
    c.count = 6;
    c.radius = 0.01f;
    c.length_variation = 0.5f;
    StrandSet h = with_children(g, c);
    float shortest = 2.0f, longest = 0.0f;
    for (size_t gi = 0; gi < g.strand_count(); ++gi) {
        float guide = arc_length(g, gi);
        for (int k = 0; k < c.count; ++k) {
            float f = arc_length(h, g.strand_count() + gi * size_t(c.count) + size_t(k)) / guide;
            shortest = std::min(shortest, f), longest = std::max(longest, f);
        }
    }
    EXPECT_GT(shortest, 0.45f);
    EXPECT_LT(shortest, 0.6f);
    EXPECT_LT(longest, 1.02f);
    EXPECT_GT(longest, 0.9f);
}

TEST(Children, BadValuesAndSceneKeys) {
    ChildStrands c;
    c.count = 2;
    c.clump = 1.5f;
    EXPECT_THROW(check_children(c), InputError);
    c.clump = 0.0f;
    c.radius = std::nanf("");
    EXPECT_THROW(check_children(c), InputError);
    c.radius = 0.5f;
    c.count = -1;
    EXPECT_THROW(check_children(c), InputError);
    nlohmann::json j = nlohmann::json::parse(
        R"({"hair": {"procedural": {"strands": 30, "segments": 8}, "children": {"count": 3, "radius": 0.3, "seed": 9}},
            "lights": {"preset": "studio", "count": 2}})");
    Scene s = build_scene(j, "");
    EXPECT_EQ(s.hair.strand_count(), 120u);
    EXPECT_NE(s.hair_description.find("3 children a guide"), std::string::npos) << s.hair_description;
    j["hair"]["children"]["length_variation"] = 2;
    try {
        build_scene(j, "");
        ADD_FAILURE() << "length_variation 2 should be refused";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("hair.children.length_variation"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace hairshade
