// Procedural hairstyles (straight, wavy, curly over the head's scalp), tangents of degenerate strands, optional arrays.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "hair/procedural.h"
#include "hair/strands.h"
#include "input_error.h"

namespace hairshade {
namespace {

ProceduralHair style(const std::string& name, int strands = 200, int segments = 40) {
    ProceduralHair spec;
    spec.style = name;
    spec.strands = strands;
    spec.segments = segments;
    return spec;
}

bool all_finite(const StrandSet& s) {
    for (const glm::vec3& p : s.points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    return true;
}

TEST(Hairstyles, DeterministicSeededAndCounted) {
    for (const char* name : {"straight", "wavy", "curly"}) {
        SCOPED_TRACE(name);
        ProceduralHair spec = style(name, 150, 21);
        StrandSet a = generate_hair(spec), b = generate_hair(spec);
        EXPECT_EQ(a.strand_count(), 150u);
        EXPECT_EQ(a.segment_count(), 150u * 21u);
        EXPECT_EQ(a.points, b.points) << "the same seed, the same hair";
        EXPECT_TRUE(all_finite(a));
        for (float r : a.radius) EXPECT_EQ(r, spec.radius);
        spec.seed = 2;
        EXPECT_NE(generate_hair(spec).points, a.points) << "another seed, another hair";
        for (const glm::vec3& t : strand_tangents(a)) EXPECT_NEAR(glm::length(t), 1.0f, 1e-5f);
    }
}

TEST(Hairstyles, ShareTheHeadsRootsAndStraightIsTheHeadWithoutAWave) {
    StrandSet head = generate_hair(style("head"));
    StrandSet straight = generate_hair(style("straight"));
    EXPECT_EQ(straight.points, head.points) << "head's default wave is 0";
    ProceduralHair waved_head = style("head");
    waved_head.wave = 0.6f;
    ProceduralHair waved_straight = style("straight");
    waved_straight.wave = 0.6f;
    EXPECT_NE(generate_hair(waved_head).points, head.points);
    EXPECT_EQ(generate_hair(waved_straight).points, straight.points) << "straight ignores the wave";
    for (const char* name : {"wavy", "curly"}) {
        StrandSet s = generate_hair(style(name));
        for (size_t k = 0; k < s.strand_count(); ++k) {
            const glm::vec3 root = s.points[s.strand_start[k]];
            ASSERT_EQ(root, head.points[head.strand_start[k]]) << name << " strand " << k;
            EXPECT_NEAR(glm::length(root), 9.0f, 1e-4f) << "roots on the scalp of radius 9";
        }
    }
}

// Sums the signed angle the offset from the straight strand turns through around the straight strand's
// tangent, from the first point where the offset is not zero.
float curl_winding(const StrandSet& curly, const StrandSet& straight, const std::vector<glm::vec3>& tangents,
                   size_t k) {
    float total = 0.0f;
    glm::vec3 previous(0.0f);
    for (uint32_t i = curly.strand_start[k]; i < curly.strand_start[k + 1]; ++i) {
        glm::vec3 axis = tangents[i];
        glm::vec3 offset = curly.points[i] - straight.points[i];
        offset -= glm::dot(offset, axis) * axis;
        if (glm::length(offset) < 1e-4f) continue;
        offset = glm::normalize(offset);
        if (glm::length(previous) > 0.0f)
            total += std::atan2(glm::dot(glm::cross(previous, offset), axis), glm::dot(previous, offset));
        previous = offset;
    }
    return total;
}

TEST(Hairstyles, CurlyStrandsTurnAroundTheFallingDirection) {
    ProceduralHair spec = style("curly", 100, 64);
    spec.curl_turns = 4.0f, spec.curl_radius = 0.5f;
    StrandSet curly = generate_hair(spec);
    StrandSet straight = generate_hair(style("straight", 100, 64));
    std::vector<glm::vec3> tangents = strand_tangents(straight);
    // the phase runs 2 pi turns t; the offset is 0 at t = 0, so the winding starts one segment later
    const float expected = 6.2831853f * spec.curl_turns * (1.0f - 1.0f / 64.0f);
    int curling = 0;
    for (size_t k = 0; k < curly.strand_count(); ++k)
        if (std::abs(std::abs(curl_winding(curly, straight, tangents, k)) - expected) < 0.15f * expected) ++curling;
    EXPECT_GE(curling, 90) << "of 100 strands, those that wind " << spec.curl_turns << " turns around their path";

    // and the tangents of the curls lean away from the path's
    std::vector<glm::vec3> curly_tangents = strand_tangents(curly);
    double mean_cos = 0.0;
    for (size_t i = 0; i < tangents.size(); ++i) mean_cos += glm::dot(tangents[i], curly_tangents[i]);
    EXPECT_LT(mean_cos / double(tangents.size()), 0.9);

    // more turns, more winding; radius 0 is the straight hair
    spec.curl_turns = 8.0f;
    EXPECT_GT(std::abs(curl_winding(generate_hair(spec), straight, tangents, 0)), 1.7f * expected);
    spec.curl_radius = 0.0f;
    EXPECT_EQ(generate_hair(spec).points, straight.points);
}

TEST(Hairstyles, WavyStrandsWaveSideways) {
    ProceduralHair spec = style("wavy", 50, 60);
    spec.wave = 1.0f, spec.wave_periods = 3.0f;
    StrandSet wavy = generate_hair(spec);
    StrandSet straight = generate_hair(style("straight", 50, 60));
    for (size_t k = 0; k < wavy.strand_count(); ++k) {
        const glm::vec3 side = wavy.major_axis[k];
        int sign_changes = 0;
        float previous = 0.0f, widest = 0.0f;
        for (uint32_t i = wavy.strand_start[k]; i < wavy.strand_start[k + 1]; ++i) {
            glm::vec3 offset = wavy.points[i] - straight.points[i];
            EXPECT_NEAR(glm::length(offset - glm::dot(offset, side) * side), 0.0f, 1e-4f) << "the wave is sideways";
            float along = glm::dot(offset, side);
            if (along * previous < 0.0f) ++sign_changes;
            if (along != 0.0f) previous = along;
            widest = std::max(widest, std::abs(along));
        }
        EXPECT_NEAR(widest, 1.0f, 0.05f) << "strand " << k;
        EXPECT_GE(sign_changes, 4) << "strand " << k; // 3 periods: 5 or 6 crossings, less the ramp at the root
        EXPECT_LE(sign_changes, 6) << "strand " << k;
    }
    ProceduralHair defaults = style("wavy", 50, 60);
    EXPECT_NE(generate_hair(defaults).points, straight.points) << "wavy has a default amplitude";
}

TEST(Hairstyles, ParametersOutOfRangeAreNamed) {
    auto message = [](ProceduralHair spec) {
        try {
            generate_hair(spec);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    ProceduralHair spec = style("curly");
    spec.curl_radius = -1.0f;
    EXPECT_NE(message(spec).find("hair.procedural.curl_radius must be 0 .. 5"), std::string::npos) << message(spec);
    spec = style("curly");
    spec.curl_turns = 1000.0f;
    EXPECT_NE(message(spec).find("curl_turns"), std::string::npos);
    spec = style("wavy");
    spec.wave_periods = -2.0f;
    EXPECT_NE(message(spec).find("wave_periods"), std::string::npos);
    spec = style("frizzy");
    EXPECT_NE(message(spec).find("known: head, straight, wavy, curly, sheet"), std::string::npos);
}

StrandSet strand_of(const std::vector<glm::vec3>& points) {
    StrandSet s;
    s.points = points;
    s.strand_start = {0, uint32_t(points.size())};
    return s;
}

TEST(StrandTangents, RepeatedPointsTakeTheNearestDefinedTangent) {
    const glm::vec3 a(0, 0, 0), b(0, -1, 0), c(1, -1, 0);
    std::vector<glm::vec3> t = strand_tangents(strand_of({a, a, b, c, c, c}));
    for (const glm::vec3& v : t) {
        ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
        EXPECT_NEAR(glm::length(v), 1.0f, 1e-6f);
    }
    EXPECT_EQ(t[0], glm::vec3(0, -1, 0)) << "a repeated root takes the next tangent";
    EXPECT_EQ(t[5], glm::vec3(1, 0, 0)) << "a repeated tip takes the previous";
    EXPECT_EQ(t[4], t[3]);

    std::vector<glm::vec3> hairpin = strand_tangents(strand_of({a, b, a}));
    EXPECT_EQ(hairpin[1], hairpin[2]) << "folding back: the point takes the next tangent";
    for (const glm::vec3& v : strand_tangents(strand_of({c, c, c}))) EXPECT_EQ(v, glm::vec3(1, 0, 0));
}

TEST(StrandSetArrays, OptionalArraysAreCheckedAndKeptOneAPoint) {
    StrandSet plain = strand_of({{0, 0, 0}, {0, 1, 0}});
    StrandSet coloured = strand_of({{1, 0, 0}, {1, 1, 0}, {1, 2, 0}});
    coloured.color = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    StrandSet s = plain;
    append_strands(s, coloured);
    EXPECT_EQ(s.points.size(), 5u);
    ASSERT_EQ(s.color.size(), 5u);
    EXPECT_EQ(s.color[0], kDefaultColor);
    EXPECT_EQ(s.color[4], glm::vec3(0, 0, 1));
    EXPECT_TRUE(s.transparency.empty());
    append_strands(s, plain);
    EXPECT_EQ(s.color.size(), 7u);
    EXPECT_EQ(s.color[6], kDefaultColor);
    finalize_strands(s, "joined");

    StrandSet wrong = coloured;
    wrong.transparency = {0.5f};
    EXPECT_THROW(finalize_strands(wrong, "wrong"), InputError);
    wrong = coloured;
    wrong.color[1].y = std::nanf("");
    EXPECT_THROW(finalize_strands(wrong, "wrong"), InputError);
}

} // namespace
} // namespace hairshade
