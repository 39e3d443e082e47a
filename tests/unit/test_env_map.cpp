// Environment maps: solid angles, lookup and rotation, downsampling, the bundled and Blender maps, bad files.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "input_error_of.h"
#include "image/env_map.h"
#include "constants.h"
#include "image/image.h"
#include "input_error.h"
#include "srbf/srbf_lights.h"

namespace hairshade {
namespace {

namespace fs = std::filesystem;

using test::input_error_of;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return text;
}

EnvironmentMap map_of(Image radiance, float rotation_deg = 0.0f) {
    EnvironmentMap map;
    map.radiance = std::move(radiance);
    map.rotation_deg = rotation_deg;
    map.source = "test map";
    return map;
}

Image noise_rgb(int width, int height, float lo, float hi, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> value(lo, hi);
    Image image(width, height, 3);
    for (float& v : image.pixels) v = value(rng);
    return image;
}

// Each texel the function's value at the texel's centre direction (no rotation).
Image sampled_at_centres(int width, const std::function<glm::vec3(const glm::vec3&)>& radiance) {
    EnvironmentMap grid = map_of(Image(width, width / 2, 3));
    for (int y = 0; y < width / 2; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec3 value = radiance(grid.texel_direction(x, y));
            for (int c = 0; c < 3; ++c) grid.radiance.at(x, y, c) = value[c];
        }
    return grid.radiance;
}

glm::dvec3 total_power(const EnvironmentMap& map) {
    glm::dvec3 sum(0.0);
    for (int y = 0; y < map.radiance.height; ++y)
        for (int x = 0; x < map.radiance.width; ++x)
            for (int c = 0; c < 3; ++c) sum[c] += double(map.radiance.at(x, y, c)) * map.texel_solid_angle(y);
    return sum;
}

glm::vec3 random_direction(std::mt19937& rng) {
    std::normal_distribution<float> normal;
    for (;;) {
        glm::vec3 d(normal(rng), normal(rng), normal(rng));
        if (glm::dot(d, d) > 1e-6f) return glm::normalize(d);
    }
}

float max_component(const glm::vec3& v) { return std::max(v.x, std::max(v.y, v.z)); }

// Three lights: one at the longitude seam (+z), one a few degrees from the zenith, one on the horizon.
const std::vector<SrbfLight>& test_lights() {
    static const std::vector<SrbfLight> lights = {
        {glm::vec3(0.0f, 0.0f, 1.0f), 0.35f, {1.0f, 0.5f, 0.25f}},
        {glm::normalize(glm::vec3(0.05f, 1.0f, 0.03f)), 0.3f, {0.2f, 0.6f, 1.0f}},
        {glm::normalize(glm::vec3(-1.0f, 0.0f, -0.4f)), 0.5f, {0.5f, 0.5f, 0.5f}},
    };
    return lights;
}

glm::vec3 test_radiance(const glm::vec3& d) { return srbf_radiance(test_lights(), d); }

// Worst |lookup - f| over random directions, relative to f's peak (1), for a map sampled at texel centres.
double worst_interpolation_error(int width, int samples) {
    const EnvironmentMap map = map_of(sampled_at_centres(width, test_radiance));
    std::mt19937 rng(11);
    double worst = 0.0;
    for (int i = 0; i < samples; ++i) {
        const glm::vec3 d = random_direction(rng);
        worst = std::max(worst, double(max_component(glm::abs(map.lookup(d) - test_radiance(d)))));
    }
    return worst;
}

// ---- solid angles, lookup, rotation, downsampling -------------------------------------------------

TEST(EnvMap, TexelSolidAnglesSumToFourPi) {
    for (int width : {2, 4, 16, 256, 1024, 4096}) {
        const EnvironmentMap map = map_of(Image(width, width / 2, 3));
        double sum = 0.0;
        for (int y = 0; y < width / 2; ++y) sum += map.texel_solid_angle(y) * width;
        EXPECT_NEAR(sum, kFourPi, 1e-12 * kFourPi) << "width " << width;
        EXPECT_DOUBLE_EQ(map.texel_solid_angle(0), map.texel_solid_angle(width / 2 - 1))
            << "rows symmetric about the equator";
    }
}

TEST(EnvMap, LookupAtTexelCentresReturnsTheTexel) {
    for (float rotation : {0.0f, 37.5f, -200.0f}) {
        const EnvironmentMap map = map_of(noise_rgb(64, 32, 0.0f, 10.0f, 3), rotation);
        double worst = 0.0;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 64; ++x) {
                const glm::vec3 seen = map.lookup(map.texel_direction(x, y));
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, double(std::fabs(seen[c] - map.radiance.at(x, y, c))));
            }
        EXPECT_LT(worst, 2e-3) << "rotation " << rotation << " (values 0 .. 10)";
    }
}

TEST(EnvMap, TexelDirectionsFollowTheDisplayMapping) {
    const EnvironmentMap map = map_of(Image(8, 4, 3));
    // row 0 is the zenith side; the texels either side of u = 0.5 look along -z; u = 0.75 is +x
    EXPECT_GT(map.texel_direction(0, 0).y, 0.9f);
    EXPECT_LT(map.texel_direction(0, 3).y, -0.9f);
    EXPECT_LT(glm::normalize(map.texel_direction(3, 1) + map.texel_direction(4, 1)).z, -0.9f);
    EXPECT_GT(glm::normalize(map.texel_direction(5, 1) + map.texel_direction(6, 1)).x, 0.9f);
}

// A feature straight ahead (-z) in the unrotated map: with rotation_deg = 90 it is seen at -x, and what
// is seen at -z is the unrotated map's +x (counterclockwise seen from above, as env_map.h says).
TEST(EnvMap, PositiveRotationTurnsTheMapCounterclockwiseSeenFromAbove) {
    const std::vector<SrbfLight> ahead = {{glm::vec3(0.0f, 0.0f, -1.0f), 0.3f, glm::vec3(1.0f)}};
    const Image radiance = sampled_at_centres(512, [&](const glm::vec3& d) { return srbf_radiance(ahead, d); });
    const EnvironmentMap unrotated = map_of(radiance), rotated = map_of(radiance, 90.0f);
    EXPECT_NEAR(unrotated.lookup({0, 0, -1}).x, 1.0f, 1e-3f);
    EXPECT_NEAR(rotated.lookup({-1, 0, 0}).x, 1.0f, 1e-3f);
    EXPECT_LT(rotated.lookup({0, 0, -1}).x, 1e-6f);
    EXPECT_LT(rotated.lookup({1, 0, 0}).x, 1e-6f);
    // the brightest texel's direction turns with the map
    int brightest_x = 0, brightest_y = 0;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 512; ++x)
            if (radiance.at(x, y, 0) > radiance.at(brightest_x, brightest_y, 0)) brightest_x = x, brightest_y = y;
    EXPECT_GT(glm::dot(rotated.texel_direction(brightest_x, brightest_y), glm::vec3(-1, 0, 0)), 0.9999f);
    // a half turn sends it behind (+z), a full turn back
    EXPECT_NEAR(map_of(radiance, 180.0f).lookup({0, 0, 1}).x, 1.0f, 1e-3f);
    EXPECT_NEAR(map_of(radiance, 360.0f).lookup({0, 0, -1}).x, 1.0f, 1e-3f);
}

// Bilinear interpolation of texel-centre samples is second order: the worst error is small and falls
// about fourfold when the resolution doubles (seam, pole and horizon lights included).
TEST(EnvMap, MapOfKnownSrbfLightsMatchesThemWithinTheInterpolationError) {
    const double coarse = worst_interpolation_error(256, 20000), fine = worst_interpolation_error(512, 20000);
    std::cout << "worst bilinear error: " << coarse << " at 256x128, " << fine << " at 512x256\n";
    EXPECT_LT(fine, 2e-3) << "relative to a peak of 1";
    EXPECT_GT(coarse / fine, 3.0) << coarse << " at 256, " << fine << " at 512";
    EXPECT_LT(coarse / fine, 5.0) << coarse << " at 256, " << fine << " at 512";
}

TEST(EnvMap, LookupOfZeroOrNonFiniteDirectionIsBlack) {
    const EnvironmentMap map = map_of(noise_rgb(16, 8, 1.0f, 2.0f, 5));
    EXPECT_EQ(map.lookup(glm::vec3(0.0f)), glm::vec3(0.0f));
    EXPECT_EQ(map.lookup(glm::vec3(std::numeric_limits<float>::quiet_NaN(), 0, 1)), glm::vec3(0.0f));
}

TEST(EnvMap, DownsampleKeepsTotalPower) {
    std::mt19937 rng(17);
    Image radiance = sampled_at_centres(512, test_radiance);
    std::uniform_real_distribution<float> noise(0.0f, 0.5f);
    for (float& v : radiance.pixels) v += noise(rng);
    const EnvironmentMap map = map_of(radiance, 20.0f);
    const glm::dvec3 before = total_power(map);
    for (int width : {256, 128, 96, 34, 2, 512}) {
        const EnvironmentMap small = downsample(map, width);
        ASSERT_EQ(small.radiance.width, width);
        ASSERT_EQ(small.radiance.height, width / 2);
        EXPECT_EQ(small.rotation_deg, 20.0f);
        const glm::dvec3 after = total_power(small);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(after[c], before[c], 1e-4 * before[c]) << "width " << width << " channel " << c;
    }
}

TEST(EnvMap, DownsampleOfConstantMapIsConstantAndFollowsTheFeature) {
    Image constant(64, 32, 3);
    std::fill(constant.pixels.begin(), constant.pixels.end(), 2.5f);
    const EnvironmentMap small = downsample(map_of(constant), 24);
    for (float v : small.radiance.pixels) EXPECT_NEAR(v, 2.5f, 1e-5f);
    const EnvironmentMap lights = map_of(sampled_at_centres(512, test_radiance));
    const EnvironmentMap coarse = downsample(lights, 64);
    EXPECT_GT(coarse.lookup({0, 0, 1}).x, 0.5f) << "the seam light is still there";
}

TEST(EnvMap, DownsampleRejectsBadWidths) {
    const EnvironmentMap map = map_of(Image(64, 32, 3));
    for (int width : {0, 1, 3, 66, -4})
        EXPECT_TRUE(contains(input_error_of([&] { downsample(map, width); }), "cannot downsample"));
}

// ---- in-memory checks ---------------------------------------------------------------------------

TEST(EnvMap, CheckCountsNanInfiniteAndNegativeTexels) {
    EnvironmentMap map = map_of(noise_rgb(64, 32, 0.5f, 1.5f, 9));
    for (int i = 0; i < 12; ++i) map.radiance.at(i, 3, i % 3) = std::numeric_limits<float>::quiet_NaN();
    map.radiance.at(0, 3, 1) = std::numeric_limits<float>::quiet_NaN(); // a second NaN channel: still one texel
    map.radiance.at(20, 5, 0) = std::numeric_limits<float>::infinity();
    map.radiance.at(21, 5, 2) = -std::numeric_limits<float>::infinity();
    for (int i = 0; i < 3; ++i) map.radiance.at(i, 9, 2) = -1.0f;
    const Image before = map.radiance;
    const std::string message = input_error_of([&] { check_environment_map(map, RepairPolicy::Reject); });
    EXPECT_TRUE(contains(message, "test map: 12 NaN, 2 infinite and 3 negative texels (of 2048")) << message;
    // the way out in the user's words: fit-env's option and the scene key, not the C++ enum
    EXPECT_TRUE(contains(message, "--repair")) << message;
    EXPECT_TRUE(contains(message, "lights.repair")) << message;
    EXPECT_FALSE(contains(message, "RepairPolicy")) << message;
    EXPECT_EQ(compare_images(map.radiance, before, 0.0f, 0.0).max_error, 0.0) << "a rejected map is left alone";
}

TEST(EnvMap, SlightlyNegativeTexelsAreClampedWithAWarning) {
    EnvironmentMap map = map_of(noise_rgb(64, 32, 0.5f, 1.5f, 9)); // mean about 1
    map.radiance.at(4, 4, 2) = -0.004f;
    map.radiance.at(5, 4, 0) = -0.01f;
    check_environment_map(map, RepairPolicy::Reject);
    EXPECT_EQ(map.radiance.at(4, 4, 2), 0.0f);
    EXPECT_EQ(map.radiance.at(5, 4, 0), 0.0f);
    EXPECT_GT(map.radiance.at(4, 4, 0), 0.0f) << "only the negative channel is clamped";
    EXPECT_TRUE(contains(joined(map.warnings), "clamped 2 slightly negative texels to 0 (lowest -0.01"))
        << joined(map.warnings);
}

TEST(EnvMap, GreyMapIsReplicatedToRgbWithAWarning) {
    Image grey(8, 4, 1);
    for (size_t i = 0; i < grey.pixels.size(); ++i) grey.pixels[i] = float(i);
    EnvironmentMap map = map_of(grey);
    check_environment_map(map, RepairPolicy::Reject);
    ASSERT_EQ(map.radiance.channels, 3);
    EXPECT_EQ(map.radiance.at(3, 2, 0), 19.0f);
    EXPECT_EQ(map.radiance.at(3, 2, 2), 19.0f);
    EXPECT_TRUE(contains(joined(map.warnings), "1-channel (grey) image replicated to RGB")) << joined(map.warnings);
}

// ---- files ------------------------------------------------------------------------------------

// A fresh folder per test, removed afterwards.
class EnvMapFiles : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() / ("hairshade_env_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    std::string written(const std::string& name, const Image& image) const {
        write_image(path(name), image);
        return path(name);
    }
    std::string load_error(const std::string& file) const {
        return input_error_of([&] { load_environment_map(file); });
    }

    fs::path dir_;
};

TEST_F(EnvMapFiles, BundledStudioMapLoads) {
    const std::string file = std::string(HAIRSHADE_SOURCE_DIR) + "/data/envmaps/studio.exr";
    const EnvironmentMap map = load_environment_map(file);
    EXPECT_EQ(map.radiance.width, 256);
    EXPECT_EQ(map.radiance.height, 128);
    EXPECT_EQ(map.radiance.channels, 3);
    EXPECT_TRUE(map.warnings.empty()) << joined(map.warnings);
    for (float v : map.radiance.pixels) {
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GT(v, 0.0f);
    }
    EXPECT_GT(max_component(map.lookup(glm::normalize(glm::vec3(0.55f, 0.55f, 0.65f)))), 10.0f) << "the key light";
    EXPECT_LT(fs::file_size(file), 500u * 1024u);
}

TEST_F(EnvMapFiles, NanTexelsAreRejectedWithTheirCount) {
    Image image = noise_rgb(64, 32, 0.5f, 1.5f, 1);
    for (int i = 0; i < 7; ++i) image.at(10 + i, 7, 1) = std::numeric_limits<float>::quiet_NaN();
    const std::string file = written("city.exr", image);
    const std::string message = load_error(file);
    EXPECT_TRUE(contains(message, file + ": 7 NaN, 0 infinite and 0 negative texels")) << message;
}

TEST_F(EnvMapFiles, InfiniteTexelsAreRejected) {
    Image image = noise_rgb(64, 32, 0.5f, 1.5f, 2);
    image.at(3, 3, 0) = std::numeric_limits<float>::infinity();
    const std::string file = written("inf.exr", image);
    const std::string message = load_error(file);
    EXPECT_TRUE(contains(message, file + ": 0 NaN, 1 infinite and 0 negative texels")) << message;
}

TEST_F(EnvMapFiles, NegativeTexelsAreRejected) {
    Image image = noise_rgb(64, 32, 0.5f, 1.5f, 3);
    image.at(3, 3, 0) = -2.0f;
    image.at(4, 3, 1) = -0.5f;
    const std::string file = written("negative.exr", image);
    const std::string message = load_error(file);
    EXPECT_TRUE(contains(message, file + ": 0 NaN, 0 infinite and 2 negative texels")) << message;
}

TEST_F(EnvMapFiles, RepairSetsBadTexelsToZeroAndWarns) {
    Image image = noise_rgb(64, 32, 0.5f, 1.5f, 4);
    image.at(1, 1, 0) = std::numeric_limits<float>::quiet_NaN();
    image.at(2, 1, 1) = std::numeric_limits<float>::infinity();
    image.at(3, 1, 2) = -3.0f;
    const std::string file = written("bad.exr", image);
    const EnvironmentMap map = load_environment_map(file, RepairPolicy::Repair);
    for (int x = 1; x <= 3; ++x)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(map.radiance.at(x, 1, c), 0.0f) << x << " " << c;
    EXPECT_EQ(map.radiance.at(4, 1, 0), image.at(4, 1, 0)) << "good texels kept";
    EXPECT_TRUE(contains(joined(map.warnings), file + ": repaired 1 NaN, 1 infinite and 1 negative texels (set to 0)"))
        << joined(map.warnings);
}

TEST_F(EnvMapFiles, NonTwoToOneImageIsRejected) {
    const std::string file = written("wide.exr", noise_rgb(1000, 400, 0.5f, 1.5f, 5));
    const std::string message = load_error(file);
    EXPECT_TRUE(contains(message, file + " is 1000x400; a latitude-longitude map is twice as wide as high")) << message;
}

TEST_F(EnvMapFiles, TruncatedFileIsRejected) {
    const std::string file = written("truncated.exr", noise_rgb(128, 64, 0.5f, 1.5f, 6));
    fs::resize_file(file, fs::file_size(file) / 2);
    const std::string message = load_error(file);
    EXPECT_TRUE(contains(message, "cannot read image '" + file + "'")) << message;
}

TEST_F(EnvMapFiles, UnreadableFileIsRejected) {
    const std::string file = path("garbage.exr");
    std::ofstream(file) << "this is not an image";
    const std::string message = load_error(file);
    EXPECT_TRUE(contains(message, "cannot read image '" + file + "'")) << message;
}

TEST_F(EnvMapFiles, MissingFileIsRejected) {
    const std::string file = path("nowhere.exr");
    const std::string message = load_error(file);
    EXPECT_TRUE(contains(message, "cannot read image '" + file + "': no such file")) << message;
}

// write_image quantises 0.5 to 128/255, which decodes to 0.2159 (0.5 itself to 0.2140).
TEST_F(EnvMapFiles, EightBitPngIsDecodedFromSrgbWithAWarning) {
    Image encoded(16, 8, 3);
    std::fill(encoded.pixels.begin(), encoded.pixels.end(), 0.5f);
    encoded.at(0, 0, 0) = 1.0f;
    encoded.at(1, 0, 0) = 0.0f;
    const std::string file = written("studio.png", encoded);
    const EnvironmentMap map = load_environment_map(file);
    EXPECT_TRUE(contains(joined(map.warnings), file + ": 8-bit image taken as sRGB-encoded")) << joined(map.warnings);
    const double decoded_128 = std::pow((128.0 / 255.0 + 0.055) / 1.055, 2.4);
    EXPECT_NEAR(map.radiance.at(5, 5, 1), decoded_128, 1e-6);
    EXPECT_NEAR(map.radiance.at(5, 5, 1), 0.214, 2.5e-3);
    EXPECT_FLOAT_EQ(map.radiance.at(0, 0, 0), 1.0f);
    EXPECT_FLOAT_EQ(map.radiance.at(1, 0, 0), 0.0f);
}

// Radiance HDR (RGBE) is floating point: read as linear, no warning.
TEST_F(EnvMapFiles, RadianceHdrIsReadAsLinear) {
    const Image image = noise_rgb(32, 16, 0.5f, 20.0f, 8);
    const std::string file = path("map.hdr");
    auto out = OIIO::ImageOutput::create(file);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(file, OIIO::ImageSpec(32, 16, 3, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()));
    ASSERT_TRUE(out->close());
    const EnvironmentMap map = load_environment_map(file);
    EXPECT_TRUE(map.warnings.empty()) << joined(map.warnings);
    // RGBE: an 8-bit mantissa per channel under the texel's largest channel's exponent
    const float largest = std::max(image.at(7, 3, 0), std::max(image.at(7, 3, 1), image.at(7, 3, 2)));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(map.radiance.at(7, 3, c), image.at(7, 3, c), largest / 128.0f) << c;
}

// ---- the Blender maps, when extracted ------------------------------------------------------------

fs::path blender_hdri_dir() {
    if (const char* dir = std::getenv("HAIRSHADE_HDRI_DIR"); dir && *dir) return dir;
    const char* home = std::getenv("HOME");
    return fs::path(home ? home : "/root") / ".cache/hairshade/hdri";
}

TEST(EnvMapBlender, EachOfTheEightMapsLoads) {
    const fs::path dir = blender_hdri_dir();
    const char* names[] = {"city", "courtyard", "forest", "interior", "night", "studio", "sunrise", "sunset"};
    for (const char* name : names)
        if (!fs::exists(dir / (std::string(name) + ".exr")))
            GTEST_SKIP() << "the Blender HDRIs are not in " << dir
                         << "; extract them with: bash scripts/extract_blender_hdris.sh";
    for (const char* name : names) {
        const EnvironmentMap map = load_environment_map((dir / (std::string(name) + ".exr")).string());
        EXPECT_EQ(map.radiance.width, 1024) << name;
        EXPECT_EQ(map.radiance.height, 512) << name;
        for (const std::string& warning : map.warnings)
            EXPECT_TRUE(contains(warning, "slightly negative")) << name << ": " << warning;
        const glm::dvec3 power = total_power(map);
        EXPECT_GT(std::min(power.x, std::min(power.y, power.z)), 0.0) << name;
        const glm::dvec3 coarse = total_power(downsample(map, 64));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(coarse[c], power[c], 1e-4 * power[c]) << name << " downsampled";
    }
}

} // namespace
} // namespace hairshade
