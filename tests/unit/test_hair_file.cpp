// Hair files: .hair round trips, .data reading, every malformed file rejected by name, and hair.file in scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "hair/hair_file.h"
#include "hair/procedural.h"
#include "input_error.h"
#include "scene/scene.h"

namespace hairshade {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    fs::path dir = fs::path(::testing::TempDir()) / "hair_file" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Little-endian bytes, as a file would hold them.
struct Bytes {
    std::vector<unsigned char> data;
    Bytes& u32(uint32_t v) {
        for (int b = 0; b < 4; ++b) data.push_back((unsigned char)(v >> (8 * b)));
        return *this;
    }
    Bytes& i32(int32_t v) { return u32(uint32_t(v)); }
    Bytes& u16(uint16_t v) {
        data.push_back((unsigned char)(v & 0xff)), data.push_back((unsigned char)(v >> 8));
        return *this;
    }
    Bytes& f32(float f) {
        uint32_t bits;
        std::memcpy(&bits, &f, 4);
        return u32(bits);
    }
    Bytes& vec3(const glm::vec3& v) { return f32(v.x).f32(v.y).f32(v.z); }
    void set_u32(size_t at, uint32_t v) {
        for (int b = 0; b < 4; ++b) data[at + size_t(b)] = (unsigned char)(v >> (8 * b));
    }
    void set_f32(size_t at, float f) {
        uint32_t bits;
        std::memcpy(&bits, &f, 4);
        set_u32(at, bits);
    }
};

void write_bytes(const fs::path& file, const std::vector<unsigned char>& bytes) {
    std::ofstream out(file, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// A .hair file of hairs with these segment counts (default two hairs, 2 and 3 segments: 7 points; point i
// at (i, 2i, -i)), the arrays the bits name, and d_segments = the first count. Offsets of the header
// fields: 4 hair_count, 8 point_count, 12 arrays, 16 d_segments, 20 d_thickness; with a segments
// array of two hairs the points start at 132.
constexpr uint32_t kSegments = 1, kPoints = 2, kThickness = 4, kTransparency = 8, kColors = 16;
Bytes two_hairs(uint32_t arrays, float d_thickness = 0.1f, const std::vector<uint16_t>& segments = {2, 3}) {
    uint32_t points = 0;
    for (uint16_t n : segments) points += n + 1u;
    Bytes b;
    b.data = {'H', 'A', 'I', 'R'};
    b.u32(uint32_t(segments.size()))
        .u32(points)
        .u32(arrays)
        .u32(segments[0])
        .f32(d_thickness)
        .f32(0.25f)
        .vec3({0.5f, 0.4f, 0.3f});
    for (int i = 0; i < 88; ++i) b.data.push_back(i < 4 ? (unsigned char)"test"[i] : 0);
    if (arrays & kSegments)
        for (uint16_t n : segments) b.u16(n);
    if (arrays & kPoints)
        for (uint32_t i = 0; i < points; ++i) b.vec3({float(i), 2.0f * float(i), -float(i)});
    if (arrays & kThickness)
        for (uint32_t i = 0; i < points; ++i) b.f32(0.02f + 0.01f * float(i));
    if (arrays & kTransparency)
        for (uint32_t i = 0; i < points; ++i) b.f32(0.1f * float(i));
    if (arrays & kColors)
        for (uint32_t i = 0; i < points; ++i) b.vec3({0.1f * float(i), 0.5f, 1.0f - 0.1f * float(i)});
    return b;
}

// The message read_hair_file throws for `file`, or "no error".
std::string read_error(const fs::path& file, const HairFileOptions& options = {}) {
    try {
        read_hair_file(file.string(), options);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

// A strand set with every optional array and strands of different lengths and radii.
StrandSet varied_hair() {
    StrandSet s;
    s.strand_start.push_back(0);
    for (int k = 0; k < 5; ++k) {
        for (int i = 0; i < 2 + 3 * k; ++i) {
            s.points.push_back({float(k), -0.5f * float(i), 0.1f * float(i * i)});
            s.radius.push_back(0.01f * float(1 + i));
            s.transparency.push_back(0.05f * float(i));
            s.color.push_back({0.2f * float(k), 0.3f, 0.01f * float(i)});
        }
        s.strand_start.push_back(uint32_t(s.points.size()));
    }
    finalize_strands(s, "test hair");
    return s;
}

TEST(HairFile, RoundTripWithEveryArray) {
    const fs::path file = fresh_dir("round_trip_all") / "varied.hair";
    StrandSet a = varied_hair();
    write_hair_file(file.string(), a);
    EXPECT_EQ(fs::file_size(file), 128u + 2u * 5u + (12u + 4u + 4u + 12u) * a.points.size())
        << "segments, points, thickness, transparency and colour arrays";
    StrandSet b = read_hair_file(file.string());
    EXPECT_EQ(b.strand_start, a.strand_start);
    EXPECT_EQ(b.points, a.points);
    EXPECT_EQ(b.radius, a.radius);
    EXPECT_EQ(b.transparency, a.transparency);
    EXPECT_EQ(b.color, a.color);
    EXPECT_EQ(b.major_axis.size(), 5u);
    EXPECT_EQ(b.modifiers.size(), 5u);
}

TEST(HairFile, RoundTripOfUniformHairUsesTheHeaderDefaults) {
    const fs::path dir = fresh_dir("round_trip_uniform");
    ProceduralHair spec;
    spec.strands = 50, spec.segments = 6, spec.radius = 0.03f, spec.style = "curly";
    StrandSet a = generate_hair(spec);
    write_hair_file((dir / "curly.hair").string(), a);
    EXPECT_EQ(fs::file_size(dir / "curly.hair"), 128u + 12u * a.points.size())
        << "one segment count and one radius: d_segments and d_thickness, only the points array";
    EXPECT_EQ(fs::directory_iterator(dir)->path().filename(), "curly.hair") << "no temporary file left";
    StrandSet b = read_hair_file((dir / "curly.hair").string());
    EXPECT_EQ(b.strand_start, a.strand_start);
    EXPECT_EQ(b.points, a.points);
    EXPECT_EQ(b.radius, a.radius);
    EXPECT_TRUE(b.transparency.empty());
    EXPECT_TRUE(b.color.empty());
}

TEST(HairFile, ReadsEachCombinationOfArrays) {
    const fs::path dir = fresh_dir("arrays");
    for (uint32_t arrays :
         {kPoints, kPoints | kSegments, kPoints | kThickness, kPoints | kSegments | kThickness | kTransparency,
          kPoints | kSegments | kColors, kPoints | kSegments | kThickness | kTransparency | kColors}) {
        SCOPED_TRACE("arrays " + std::to_string(arrays));
        // without a segments array every hair has d_segments: two of 3 here (8 points)
        const bool listed = arrays & kSegments;
        Bytes b = listed ? two_hairs(arrays) : two_hairs(arrays, 0.1f, {3, 3});
        const fs::path file = dir / ("h" + std::to_string(arrays) + ".hair");
        write_bytes(file, b.data);
        StrandSet s = read_hair_file(file.string());
        const size_t points = listed ? 7 : 8;
        EXPECT_EQ(s.strand_count(), 2u);
        EXPECT_EQ(s.points.size(), points);
        EXPECT_EQ(s.strand_start[1], listed ? 3u : 4u);
        EXPECT_EQ(s.points[5], glm::vec3(5.0f, 10.0f, -5.0f));
        const float radius = arrays & kThickness ? 0.5f * 0.04f : 0.5f * 0.1f; // thickness is a diameter
        EXPECT_FLOAT_EQ(s.radius[2], radius);
        EXPECT_EQ(s.transparency.size(), arrays & kTransparency ? points : 0u);
        EXPECT_EQ(s.color.size(), arrays & kColors ? points : 0u);
        if (arrays & kTransparency) {
            EXPECT_FLOAT_EQ(s.transparency[3], 0.3f);
        }
        if (arrays & kColors) {
            EXPECT_FLOAT_EQ(s.color[3].z, 0.7f);
        }
    }
}

TEST(HairFile, WithoutThicknessTheRadiusFollowsTheHairsSize) {
    const fs::path dir = fresh_dir("default_radius");
    Bytes b = two_hairs(kSegments | kPoints, 0.0f);
    write_bytes(dir / "no_thickness.hair", b.data);
    StrandSet s = read_hair_file((dir / "no_thickness.hair").string());
    // the points span (0, 0, -6) .. (6, 12, 0): half the diagonal is sqrt(36 + 144 + 36) / 2
    const float expected = kDefaultRadiusPerBoundingRadius * 0.5f * std::sqrt(216.0f);
    for (float r : s.radius) EXPECT_FLOAT_EQ(r, expected);
    b.set_f32(20, -1.0f);
    write_bytes(dir / "negative.hair", b.data);
    EXPECT_FLOAT_EQ(read_hair_file((dir / "negative.hair").string()).radius[0], expected);
}

TEST(HairFile, ScaleAndRadiusOptions) {
    const fs::path file = fresh_dir("options") / "h.hair";
    write_bytes(file, two_hairs(kSegments | kPoints | kThickness).data);
    HairFileOptions scaled;
    scaled.scale = 10.0f;
    StrandSet s = read_hair_file(file.string(), scaled);
    EXPECT_EQ(s.points[6], glm::vec3(60.0f, 120.0f, -60.0f));
    EXPECT_FLOAT_EQ(s.radius[0], 10.0f * 0.01f);
    HairFileOptions thin;
    thin.radius = 0.003f;
    for (float r : read_hair_file(file.string(), thin).radius) EXPECT_EQ(r, 0.003f);
    Bytes zero = two_hairs(kSegments | kPoints | kThickness);
    zero.set_f32(132 + 84 + 4, 0.0f);
    write_bytes(file.parent_path() / "zero.hair", zero.data);
    EXPECT_NE(read_error(file.parent_path() / "zero.hair").find("must be positive"), std::string::npos);
    EXPECT_EQ(read_hair_file((file.parent_path() / "zero.hair").string(), thin).radius[1], 0.003f)
        << "hair.radius replaces a thickness of 0";
    HairFileOptions zero_scale;
    zero_scale.scale = 0.0f;
    EXPECT_NE(read_error(file, zero_scale).find("scale"), std::string::npos);
}

TEST(HairFile, UnknownArrayBitsFromThirtyTwoUpAreIgnored) {
    const fs::path file = fresh_dir("unknown_bits") / "h.hair";
    write_bytes(file, two_hairs(kSegments | kPoints | 32u | (1u << 20) | (1u << 31)).data);
    EXPECT_EQ(read_hair_file(file.string()).strand_count(), 2u);
}

struct BadFile {
    const char* name;
    std::vector<unsigned char> bytes;
    const char* problem; // a fragment of the message
};

TEST(HairFile, EveryMalformedHairFileIsRejectedByNameAndProblem) {
    const fs::path dir = fresh_dir("bad_hair");
    const uint32_t all = kSegments | kPoints | kThickness;
    auto with = [&](auto change) {
        Bytes b = two_hairs(all);
        change(b);
        return b.data;
    };
    const std::vector<BadFile> cases = {
        {"empty", {}, "truncated header"},
        {"short_header", with([](Bytes& b) { b.data.resize(100); }), "truncated header"},
        {"bad_magic", with([](Bytes& b) { b.data[3] = 'X'; }), "bad magic \"HAIX\""},
        {"zero_hairs", with([](Bytes& b) { b.set_u32(4, 0); }), "hair_count is 0"},
        {"zero_points", with([](Bytes& b) { b.set_u32(8, 0); }), "point_count is 0"},
        {"no_points_array", with([](Bytes& b) { b.set_u32(12, kSegments | kThickness); }), "no points array"},
        {"point_count_too_big", with([](Bytes& b) { b.set_u32(8, 12); }), "truncated points array"},
        {"point_count_too_small", with([](Bytes& b) { b.set_u32(8, 6); }), "trailing bytes"},
        {"segments_sum_lies", with([](Bytes& b) { b.data[128 + 2] = 4; }), "the segments array makes 8 points"},
        {"hair_of_one_point", with([](Bytes& b) { b.data[128] = 0, b.data[130] = 5; }), "hair 0 has 0 segments"},
        {"d_segments_zero", with([](Bytes& b) {
             b.set_u32(12, kPoints);
             b.set_u32(16, 0);
         }),
         "d_segments is 0"},
        {"d_segments_lies", with([](Bytes& b) {
             b.set_u32(12, kPoints | kThickness);
             b.set_u32(16, 2);
         }),
         "the header lies"},
        {"truncated_thickness", with([](Bytes& b) { b.data.resize(b.data.size() - 5); }), "truncated thickness array"},
        {"truncated_segments", with([](Bytes& b) { b.data.resize(129); }), "truncated segments array"},
        {"trailing_bytes", with([](Bytes& b) {
             b.data.insert(b.data.end(), {1, 2, 3});
         }),
         "3 trailing bytes"},
        {"nan_point", with([](Bytes& b) { b.set_f32(132 + 12 * 4 + 4, std::nanf("")); }),
         "point 4 has a coordinate that is NaN"},
        {"inf_point", with([](Bytes& b) { b.set_f32(132, std::numeric_limits<float>::infinity()); }),
         "point 0 has a coordinate"},
        {"nan_thickness", with([](Bytes& b) { b.set_f32(132 + 84 + 8, std::nanf("")); }),
         "thickness of point 2 is NaN"},
        {"zero_thickness", with([](Bytes& b) { b.set_f32(132 + 84, 0.0f); }), "must be positive"},
        {"nan_d_thickness", with([](Bytes& b) {
             b.set_u32(12, kSegments | kPoints);
             b.data.resize(132 + 84);
             b.set_f32(20, std::nanf(""));
         }),
         "d_thickness is NaN"},
        // counts that would ask for gigabytes are refused from the file's size, before any allocation
        {"absurd_counts", with([](Bytes& b) {
             b.set_u32(4, 0x7fffffffu);
             b.set_u32(8, 0xffffffffu);
         }),
         "truncated segments array: it needs 4294967294 bytes"},
        {"absurd_point_count", with([](Bytes& b) {
             b.set_u32(4, 1);
             b.set_u32(8, 0xffffffffu);
             b.set_u32(12, kPoints);
             b.set_u32(16, 0xfffffffeu);
         }),
         "truncated points array: it needs 51539607540 bytes"},
    };
    for (const BadFile& c : cases) {
        SCOPED_TRACE(c.name);
        const fs::path file = dir / (std::string(c.name) + ".hair");
        write_bytes(file, c.bytes);
        const std::string message = read_error(file);
        EXPECT_NE(message.find("hair file " + file.string() + ": "), std::string::npos) << message;
        EXPECT_NE(message.find(c.problem), std::string::npos) << "expected \"" << c.problem << "\" in: " << message;
    }
}

TEST(HairFile, MissingUnreadableAndUnknownFilesAreNamed) {
    const fs::path dir = fresh_dir("missing");
    EXPECT_NE(read_error(dir / "nowhere.hair").find("hair file " + (dir / "nowhere.hair").string() + ": cannot open"),
              std::string::npos);
    fs::create_directories(dir / "folder.hair");
    EXPECT_NE(read_error(dir / "folder.hair").find("not a regular file"), std::string::npos);
    write_bytes(dir / "h.obj", {1, 2, 3});
    EXPECT_NE(read_error(dir / "h.obj").find("unknown extension '.obj'"), std::string::npos);
    write_bytes(dir / "upper.HAIR", two_hairs(kSegments | kPoints).data);
    EXPECT_EQ(read_hair_file((dir / "upper.HAIR").string()).strand_count(), 2u) << "extensions are case-insensitive";
}

// A USC-HairSalon .data file: int32 strands, per strand int32 n and n points.
Bytes usc(const std::vector<std::vector<glm::vec3>>& strands) {
    Bytes b;
    b.i32(int32_t(strands.size()));
    for (const auto& s : strands) {
        b.i32(int32_t(s.size()));
        for (const glm::vec3& p : s) b.vec3(p);
    }
    return b;
}

TEST(HairFile, ReadsUscDataAndSkipsOnePointStrandsWithACountedWarning) {
    const fs::path file = fresh_dir("usc") / "hair.data";
    write_bytes(file,
                usc({{{0, 0, 0}, {0, -1, 0}, {0, -2, 0.5f}}, {{5, 5, 5}}, {{1, 0, 0}, {1, -1, 0}}, {{2, 2, 2}}}).data);
    std::vector<std::string> warnings;
    HairFileOptions options;
    options.warnings = &warnings;
    StrandSet s = read_hair_file(file.string(), options);
    ASSERT_EQ(s.strand_count(), 2u);
    EXPECT_EQ(s.strand_start, (std::vector<uint32_t>{0, 3, 5}));
    EXPECT_EQ(s.points[4], glm::vec3(1, -1, 0));
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("skipped 2 of 4 strands that have a single point"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find(file.string()), std::string::npos) << warnings[0];
    // no thickness in the format: the default radius from the points' box (0,-2,0) .. (1,0,0.5)
    const float expected = kDefaultRadiusPerBoundingRadius * 0.5f * std::sqrt(1.0f + 4.0f + 0.25f);
    for (float r : s.radius) EXPECT_FLOAT_EQ(r, expected);
}

TEST(HairFile, EveryMalformedUscFileIsRejectedByNameAndProblem) {
    const fs::path dir = fresh_dir("bad_usc");
    const std::vector<glm::vec3> two = {{0, 0, 0}, {0, 1, 0}};
    auto with = [&](auto change) {
        Bytes b = usc({two, two});
        change(b);
        return b.data;
    };
    const std::vector<BadFile> cases = {
        {"empty", {}, "no strand count"},
        {"zero_strands", usc({}).data, "the strand count is 0"},
        {"negative_strands", with([](Bytes& b) { b.set_u32(0, uint32_t(-3)); }), "the strand count is -3"},
        {"absurd_strands", with([](Bytes& b) { b.set_u32(0, 1000000000u); }),
         "the strand count 1000000000 needs at least"},
        {"strand_of_no_points", usc({two, {}, two}).data, "strand 1 has no points (n = 0)"},
        {"negative_points", with([](Bytes& b) { b.set_u32(4, uint32_t(-1)); }), "strand 0 has a negative point count"},
        {"absurd_points", with([](Bytes& b) { b.set_u32(4, 0x7fffffffu); }), "truncated in strand 0"},
        {"truncated_points", with([](Bytes& b) { b.data.resize(b.data.size() - 2); }), "truncated in strand 1"},
        {"truncated_count", with([](Bytes& b) { b.data.resize(4 + 4 + 24 + 2); }), "truncated at strand 1 of 2"},
        {"trailing_bytes", with([](Bytes& b) { b.data.push_back(0); }), "1 trailing bytes"},
        {"only_single_points", usc({{{1, 1, 1}}, {{2, 2, 2}}}).data, "none of its 2 strands has two or more points"},
        {"nan_point", with([](Bytes& b) { b.set_f32(4 + 4 + 12 + 4, std::nanf("")); }),
         "point 1 of strand 0 has a coordinate that is NaN"},
    };
    for (const BadFile& c : cases) {
        SCOPED_TRACE(c.name);
        const fs::path file = dir / (std::string(c.name) + ".data");
        write_bytes(file, c.bytes);
        const std::string message = read_error(file);
        EXPECT_NE(message.find("hair file " + file.string() + ": "), std::string::npos) << message;
        EXPECT_NE(message.find(c.problem), std::string::npos) << "expected \"" << c.problem << "\" in: " << message;
    }
}

TEST(HairFile, WritingFailsCleanly) {
    const fs::path dir = fresh_dir("write_fail");
    StrandSet hair = varied_hair();
    auto write_error = [&](const fs::path& file, const StrandSet& h) {
        try {
            write_hair_file(file.string(), h);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(write_error(dir / "missing" / "h.hair", hair)
                  .find("cannot write hair file " + (dir / "missing" / "h.hair").string()),
              std::string::npos);
    EXPECT_NE(write_error(dir / "h.data", hair).find("must end in .hair"), std::string::npos);
    StrandSet long_strand;
    long_strand.strand_start = {0, 70000};
    long_strand.points.assign(70000, glm::vec3(0.0f));
    long_strand.radius.assign(70000, 0.01f);
    EXPECT_NE(write_error(dir / "long.hair", long_strand).find("strand 0 has 70000 points"), std::string::npos);
    StrandSet nan_radius = hair;
    nan_radius.radius[3] = std::nanf("");
    EXPECT_NE(write_error(dir / "nan.hair", nan_radius).find("radius of point 3"), std::string::npos);
    EXPECT_TRUE(fs::is_empty(dir)) << "a failed write leaves nothing";
    // an existing file is replaced whole
    write_hair_file((dir / "h.hair").string(), hair);
    write_hair_file((dir / "h.hair").string(), generate_hair(ProceduralHair{}));
    EXPECT_EQ(read_hair_file((dir / "h.hair").string()).strand_count(), size_t(ProceduralHair{}.strands));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(HairFile, TheBundledHairLoads) {
    StrandSet s = read_hair_file(std::string(HAIRSHADE_SOURCE_DIR) + "/data/hair/curly.hair");
    EXPECT_EQ(s.strand_count(), 1000u);
    EXPECT_EQ(s.segment_count(), 32000u);
    Bounds b = bounds_of(s);
    EXPECT_GT(b.radius(), 10.0f);
    EXPECT_LT(b.radius(), 30.0f);
}

// hair.file in a scene: relative to the scene's folder, with hair.radius and hair.scale.
TEST(HairFile, SceneHairFileKeys) {
    const fs::path dir = fresh_dir("scene");
    write_bytes(dir / "two.hair", two_hairs(kSegments | kPoints | kThickness).data);
    auto build = [&](const std::string& hair) {
        nlohmann::json j =
            nlohmann::json::parse(R"({"hair": )" + hair + R"(, "lights": {"preset": "studio", "count": 2}})");
        return build_scene(j, dir.string());
    };
    auto error = [&](const std::string& hair) {
        try {
            build(hair);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    Scene s = build(R"({"file": "two.hair"})");
    EXPECT_EQ(s.hair.strand_count(), 2u);
    EXPECT_FLOAT_EQ(s.hair.radius[0], 0.01f);
    EXPECT_NE(s.hair_description.find("two.hair"), std::string::npos);
    Scene t = build(R"({"file": "two.hair", "radius": 0.5, "scale": 2})");
    EXPECT_EQ(t.hair.points[1], glm::vec3(2.0f, 4.0f, -2.0f));
    EXPECT_FLOAT_EQ(t.hair.radius[4], 0.5f);
    EXPECT_NE(error(R"({"file": "missing.hair"})").find((dir / "missing.hair").string()), std::string::npos);
    EXPECT_NE(error(R"({"file": "two.hair", "procedural": {}})").find("not both"), std::string::npos);
    EXPECT_NE(error(R"({"file": "two.hair", "radius": 0})").find("hair.radius"), std::string::npos);
    EXPECT_NE(error(R"({"file": "two.hair", "scale": -1})").find("hair.scale"), std::string::npos);
    EXPECT_NE(error(R"({"radius": 0.1})").find("hair.procedural.radius"), std::string::npos);
    EXPECT_NE(error(R"({"file": "two.hair", "colour": 1})").find("unknown key 'hair.colour'"), std::string::npos);
}

} // namespace
} // namespace hairshade
