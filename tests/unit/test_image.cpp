// Image files (PNG/EXR round trips, atomic writes, read errors), comparison, difference and the golden helper.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <unistd.h>

#include "input_error_of.h"
#include "../gpu/golden.h"
#include "image/image.h"
#include "input_error.h"

namespace hairshade {
namespace {

namespace fs = std::filesystem;

using test::input_error_of;

// Values spread over [lo, hi] so that compression cannot shrink the file much.
Image noise_image(int w, int h, int c, float lo, float hi, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> value(lo, hi);
    Image image(w, h, c);
    for (float& v : image.pixels) v = value(rng);
    return image;
}

std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

void cut_file_in_half(const fs::path& path) { fs::resize_file(path, fs::file_size(path) / 2); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A fresh folder per test, removed afterwards.
class ImageFiles : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("hairshade_image_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string file(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

TEST_F(ImageFiles, PngRoundTripIsWithinOneStepOf255ForOneToFourChannels) {
    for (int channels = 1; channels <= 4; ++channels) {
        const Image original = noise_image(13, 7, channels, 0.0f, 1.0f, unsigned(channels));
        const std::string path = file("round_trip_" + std::to_string(channels) + ".png");
        write_image(path, original);
        const Image read = read_image(path);
        ASSERT_EQ(read.width, 13);
        ASSERT_EQ(read.height, 7);
        ASSERT_EQ(read.channels, channels);
        for (size_t i = 0; i < original.pixels.size(); ++i) {
            EXPECT_NEAR(read.pixels[i], original.pixels[i], 0.5f / 255.0f + 1e-6f)
                << channels << " channels, value " << i;
            EXPECT_NEAR(read.pixels[i] * 255.0f, std::round(read.pixels[i] * 255.0f), 1e-3f);
        }
    }
}

TEST_F(ImageFiles, PngClampsAndRoundsToNearest8BitValue) {
    Image image(4, 1, 1);
    image.pixels = {-0.5f, 1.7f, 128.4f / 255.0f, 128.6f / 255.0f};
    write_image(file("clamp.png"), image);
    const Image read = read_image(file("clamp.png"));
    EXPECT_EQ(read.pixels[0], 0.0f);
    EXPECT_EQ(read.pixels[1], 1.0f);
    EXPECT_NEAR(read.pixels[2] * 255.0f, 128.0f, 1e-3f);
    EXPECT_NEAR(read.pixels[3] * 255.0f, 129.0f, 1e-3f);
}

TEST_F(ImageFiles, PngKeepsColourUnderZeroAlpha) {
    Image image(1, 1, 4);
    image.pixels = {0.6f, 0.4f, 0.2f, 0.0f};
    write_image(file("alpha.png"), image);
    const Image read = read_image(file("alpha.png"));
    EXPECT_NEAR(read.pixels[0], 0.6f, 0.5f / 255.0f);
    EXPECT_NEAR(read.pixels[1], 0.4f, 0.5f / 255.0f);
    EXPECT_NEAR(read.pixels[2], 0.2f, 0.5f / 255.0f);
    EXPECT_EQ(read.pixels[3], 0.0f);
}

TEST_F(ImageFiles, ExrRoundTripKeepsExactFloatsIncludingAboveOne) {
    for (int channels = 1; channels <= 4; ++channels) {
        Image original = noise_image(9, 5, channels, -2.0f, 40.0f, unsigned(10 + channels));
        original.pixels[0] = 1e-30f;
        original.pixels[1] = 65504.5f;
        const std::string path = file("round_trip_" + std::to_string(channels) + ".exr");
        write_image(path, original);
        const Image read = read_image(path);
        ASSERT_EQ(read.width, 9);
        ASSERT_EQ(read.height, 5);
        ASSERT_EQ(read.channels, channels);
        EXPECT_EQ(read.pixels, original.pixels) << channels << " channels";
    }
}

TEST_F(ImageFiles, ExtensionIsCaseInsensitive) {
    const Image original = noise_image(3, 2, 3, 0.0f, 5.0f);
    write_image(file("upper.EXR"), original);
    EXPECT_EQ(read_image(file("upper.EXR")).pixels, original.pixels);
    EXPECT_NO_THROW(write_image(file("upper.Png"), noise_image(3, 2, 3, 0.0f, 1.0f)));
}

TEST_F(ImageFiles, UnknownExtensionIsRejectedListingSupportedOnes) {
    const std::string message = input_error_of([&] { write_image(file("picture.jpg"), Image(2, 2, 3)); });
    EXPECT_TRUE(contains(message, "picture.jpg")) << message;
    EXPECT_TRUE(contains(message, ".png")) << message;
    EXPECT_TRUE(contains(message, ".exr")) << message;
    EXPECT_TRUE(input_error_of([&] { write_image(file("no_extension"), Image(2, 2, 3)); }) != "");
    EXPECT_TRUE(names_in(dir_).empty());
}

TEST_F(ImageFiles, EmptyOrInconsistentImagesAreRejected) {
    EXPECT_TRUE(contains(input_error_of([&] { write_image(file("empty.png"), Image()); }), "empty.png"));
    Image short_buffer(4, 4, 3);
    short_buffer.pixels.resize(5);
    EXPECT_NE(input_error_of([&] { write_image(file("short.exr"), short_buffer); }), "");
    EXPECT_NE(input_error_of([&] { write_image(file("five.png"), Image(2, 2, 5)); }), "");
    EXPECT_TRUE(names_in(dir_).empty());
}

TEST_F(ImageFiles, SuccessfulWriteLeavesOnlyTheFinalFile) {
    write_image(file("final.png"), noise_image(8, 8, 3, 0.0f, 1.0f));
    write_image(file("final.exr"), noise_image(8, 8, 3, 0.0f, 1.0f));
    EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"final.exr", "final.png"}));
}

TEST_F(ImageFiles, WriteReplacesAnExistingFile) {
    write_image(file("replace.exr"), noise_image(4, 4, 1, 0.0f, 1.0f, 1));
    const Image second = noise_image(6, 2, 2, 0.0f, 1.0f, 2);
    write_image(file("replace.exr"), second);
    EXPECT_EQ(read_image(file("replace.exr")).pixels, second.pixels);
    EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"replace.exr"}));
}

TEST_F(ImageFiles, WriteIntoMissingDirectoryThrowsAndLeavesNothing) {
    const std::string path = file("missing/sub/out.png");
    const std::string message = input_error_of([&] { write_image(path, noise_image(4, 4, 3, 0.0f, 1.0f)); });
    EXPECT_TRUE(contains(message, path)) << message;
    EXPECT_TRUE(contains(message, "does not exist")) << message;
    EXPECT_TRUE(names_in(dir_).empty());
}

TEST_F(ImageFiles, WriteIntoReadOnlyDirectoryThrowsAndLeavesNothing) {
    if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
    const fs::path locked = dir_ / "locked";
    fs::create_directories(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    const std::string path = (locked / "out.exr").string();
    const std::string message = input_error_of([&] { write_image(path, noise_image(4, 4, 3, 0.0f, 1.0f)); });
    fs::permissions(locked, fs::perms::owner_all);
    EXPECT_TRUE(contains(message, path)) << message;
    EXPECT_TRUE(names_in(locked).empty());
}

TEST_F(ImageFiles, FailedRenameRemovesTheTemporary) {
    const fs::path occupied = dir_ / "occupied.png";
    fs::create_directories(occupied / "inside");
    const std::string message =
        input_error_of([&] { write_image(occupied.string(), noise_image(4, 4, 3, 0.0f, 1.0f)); });
    EXPECT_TRUE(contains(message, occupied.string())) << message;
    EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"occupied.png"}));
}

void expect_read_error_names_file(const std::string& path) {
    const std::string message = input_error_of([&] { read_image(path); });
    EXPECT_NE(message, "") << path << " was read without an error";
    EXPECT_TRUE(contains(message, fs::path(path).filename().string())) << message;
    std::cout << "[read error] " << message << "\n";
}

TEST_F(ImageFiles, ReadingAMissingFileNamesIt) {
    expect_read_error_names_file(file("does_not_exist.png"));
    EXPECT_TRUE(contains(input_error_of([&] { read_image(file("does_not_exist.png")); }), "no such file"));
}

TEST_F(ImageFiles, ReadingATextFileNamedPngNamesIt) {
    std::ofstream(file("text.png")) << "this is not a picture\n";
    expect_read_error_names_file(file("text.png"));
}

TEST_F(ImageFiles, ReadingADirectoryNamesIt) { expect_read_error_names_file(dir_.string()); }

TEST_F(ImageFiles, ReadingATruncatedPngNamesIt) {
    write_image(file("cut.png"), noise_image(64, 64, 3, 0.0f, 1.0f));
    cut_file_in_half(file("cut.png"));
    expect_read_error_names_file(file("cut.png"));
}

TEST_F(ImageFiles, ReadingATruncatedExrNamesIt) {
    write_image(file("cut.exr"), noise_image(64, 64, 3, 0.0f, 1.0f));
    cut_file_in_half(file("cut.exr"));
    expect_read_error_names_file(file("cut.exr"));
}

TEST_F(ImageFiles, ReadingAnExrCutInsideItsHeaderNamesIt) {
    write_image(file("header.exr"), noise_image(64, 64, 3, 0.0f, 1.0f));
    fs::resize_file(file("header.exr"), 40);
    expect_read_error_names_file(file("header.exr"));
}

TEST(ImageCompare, IdenticalImagesMatchWithZeroError) {
    const Image image = noise_image(8, 8, 3, 0.0f, 1.0f);
    const ImageComparison r = compare_images(image, image, 0.0f, 0.0);
    EXPECT_TRUE(r.same_shape);
    EXPECT_TRUE(r.matches);
    EXPECT_EQ(r.max_error, 0.0);
    EXPECT_EQ(r.mean_error, 0.0);
    EXPECT_EQ(r.failing_pixels, 0u);
    EXPECT_EQ(r.total_pixels, 64u);
}

TEST(ImageCompare, OnePixelBeyondThresholdFailsOnlyWithoutAllowance) {
    const Image expected(8, 8, 3);
    Image actual = expected;
    actual.at(5, 2, 1) = 0.25f;
    const ImageComparison strict = compare_images(actual, expected, 0.1f, 0.0);
    EXPECT_FALSE(strict.matches);
    EXPECT_EQ(strict.failing_pixels, 1u);
    EXPECT_NEAR(strict.max_error, 0.25, 1e-7);
    EXPECT_NEAR(strict.mean_error, 0.25 / 192.0, 1e-9);
    EXPECT_TRUE(compare_images(actual, expected, 0.1f, 1.0 / 64.0).matches);
    EXPECT_TRUE(compare_images(actual, expected, 0.1f, 0.5).matches);
    EXPECT_TRUE(compare_images(actual, expected, 0.25f, 0.0).matches) << "equal to the threshold passes";
}

TEST(ImageCompare, PixelCountsOnceWhateverItsFailingChannels) {
    const Image expected(4, 4, 3);
    Image actual = expected;
    for (int c = 0; c < 3; ++c) actual.at(1, 1, c) = 1.0f;
    actual.at(2, 3, 0) = 0.01f;
    const ImageComparison r = compare_images(actual, expected, 0.02f, 0.0);
    EXPECT_EQ(r.failing_pixels, 1u);
    EXPECT_EQ(r.total_pixels, 16u);
}

TEST(ImageCompare, ShapeMismatchNeverMatches) {
    const ImageComparison size = compare_images(Image(8, 8, 3), Image(8, 4, 3), 1.0f, 1.0);
    EXPECT_FALSE(size.same_shape);
    EXPECT_FALSE(size.matches);
    EXPECT_TRUE(contains(size.message, "8x8x3")) << size.message;
    EXPECT_TRUE(contains(size.message, "8x4x3")) << size.message;
    EXPECT_FALSE(compare_images(Image(8, 8, 3), Image(8, 8, 4), 1.0f, 1.0).matches);
}

TEST(ImageCompare, NaNFailsUnlessOnBothSides) {
    Image a(2, 1, 1), b(2, 1, 1);
    a.pixels[0] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(compare_images(a, b, 1e9f, 0.0).matches);
    b.pixels[0] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_TRUE(compare_images(a, b, 0.0f, 0.0).matches);
}

TEST(ImageCompare, MessageStatesSizeErrorsAndAllowance) {
    const Image expected(64, 64, 3);
    Image actual = expected;
    for (int x = 0; x < 12; ++x) actual.at(x, 0, 0) = 0.0123f;
    const ImageComparison r = compare_images(actual, expected, 0.01f, 0.005);
    EXPECT_EQ(r.message, "64x64: max 0.0123, mean 0.0000, 12 of 4096 pixels (0.29%) over 0.0100 (allowed 0.50%)");
    EXPECT_TRUE(r.matches);
}

TEST(ImageDifference, ScalesAbsoluteDifferenceAndClampsToOne) {
    Image a(3, 1, 1), b(3, 1, 1);
    a.pixels = {0.5f, 0.1f, 0.9f};
    b.pixels = {0.4f, 0.2f, 0.0f};
    const Image d = difference_image(a, b, 4.0f);
    ASSERT_EQ(d.width, 3);
    ASSERT_EQ(d.channels, 1);
    EXPECT_NEAR(d.pixels[0], 0.4f, 1e-6f);
    EXPECT_NEAR(d.pixels[1], 0.4f, 1e-6f);
    EXPECT_EQ(d.pixels[2], 1.0f);
    EXPECT_THROW(difference_image(Image(2, 2, 3), Image(2, 2, 1), 1.0f), std::invalid_argument);
}

// Sets or clears an environment variable for one test.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        value ? ::setenv(name, value, 1) : ::unsetenv(name);
    }
    ~ScopedEnv() { old_ ? ::setenv(name_, old_->c_str(), 1) : ::unsetenv(name_); }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* name_;
    std::optional<std::string> old_;
};

// Named Image* (not Golden*) so the golden regeneration filter does not run these.
class ImageGolden : public ImageFiles {
protected:
    std::string golden_dir() const { return file("golden"); }
    std::string failure_dir() const { return file("failures"); }
    ::testing::AssertionResult check(const Image& image, float threshold = 0.02f, double allowed = 0.0) {
        return matches_golden(image, "scene", threshold, allowed, golden_dir(), failure_dir());
    }
    ScopedEnv no_update_{"HAIRSHADE_UPDATE_GOLDEN", nullptr};
};

TEST_F(ImageGolden, MatchingImagePassesAndWritesNothing) {
    const Image image = noise_image(16, 16, 3, 0.0f, 1.0f);
    fs::create_directories(golden_dir());
    write_image(golden_dir() + "/scene.png", image);
    EXPECT_TRUE(check(image));
    EXPECT_FALSE(fs::exists(failure_dir()));
}

TEST_F(ImageGolden, FailingComparisonWritesActualAndDifference) {
    const Image golden = noise_image(16, 16, 3, 0.0f, 1.0f);
    fs::create_directories(golden_dir());
    write_image(golden_dir() + "/scene.png", golden);
    Image actual = read_image(golden_dir() + "/scene.png");
    actual.at(3, 4, 0) = actual.at(3, 4, 0) > 0.5f ? 0.0f : 1.0f;

    const ::testing::AssertionResult result = check(actual);
    EXPECT_FALSE(result);
    const std::string message = result.message();
    const std::string actual_path = failure_dir() + "/scene.actual.png";
    const std::string diff_path = failure_dir() + "/scene.diff.png";
    EXPECT_TRUE(contains(message, actual_path)) << message;
    EXPECT_TRUE(contains(message, diff_path)) << message;
    EXPECT_TRUE(contains(message, "1 of 256 pixels")) << message;
    EXPECT_TRUE(contains(message, "HAIRSHADE_UPDATE_GOLDEN=1")) << message;
    EXPECT_TRUE(compare_images(read_image(actual_path), actual, 0.5f / 255.0f + 1e-6f, 0.0).matches);
    const Image diff = read_image(diff_path);
    EXPECT_EQ(diff.at(3, 4, 0), 1.0f);
    EXPECT_EQ(diff.at(0, 0, 0), 0.0f);
    EXPECT_TRUE(check(actual, 0.02f, 1.0 / 256.0)) << "within the allowance";
}

TEST_F(ImageGolden, ShapeMismatchFailsAndWritesOnlyTheActual) {
    fs::create_directories(golden_dir());
    write_image(golden_dir() + "/scene.png", Image(8, 8, 3));
    EXPECT_FALSE(check(Image(8, 4, 3), 1.0f, 1.0));
    EXPECT_TRUE(fs::exists(failure_dir() + "/scene.actual.png"));
    EXPECT_FALSE(fs::exists(failure_dir() + "/scene.diff.png"));
}

TEST_F(ImageGolden, MissingGoldenFailsWithTheRegenerateCommand) {
    const ::testing::AssertionResult result = check(Image(4, 4, 3));
    EXPECT_FALSE(result);
    const std::string message = result.message();
    EXPECT_TRUE(contains(message, "missing")) << message;
    EXPECT_TRUE(contains(message, "HAIRSHADE_UPDATE_GOLDEN=1 build/bin/hairshade_gpu_tests --gtest_filter='Golden*'"))
        << message;
    EXPECT_TRUE(fs::exists(failure_dir() + "/scene.actual.png"));
}

TEST_F(ImageGolden, UpdateModeWritesTheGoldenAndSucceeds) {
    const Image image = noise_image(8, 8, 4, 0.0f, 1.0f);
    {
        ScopedEnv update("HAIRSHADE_UPDATE_GOLDEN", "1");
        EXPECT_TRUE(check(image));
    }
    EXPECT_TRUE(fs::exists(golden_dir() + "/scene.png"));
    EXPECT_TRUE(check(image, 0.5f / 255.0f + 1e-6f, 0.0));
}

TEST_F(ImageGolden, DefaultFoldersFollowTheEnvironment) {
    EXPECT_EQ(default_golden_dir(), std::string(HAIRSHADE_SOURCE_DIR) + "/tests/golden");
    {
        ScopedEnv out("HAIRSHADE_GOLDEN_OUT", "/tmp/somewhere");
        EXPECT_EQ(default_golden_failure_dir(), "/tmp/somewhere");
    }
    ScopedEnv unset("HAIRSHADE_GOLDEN_OUT", nullptr);
    EXPECT_EQ(default_golden_failure_dir(), std::string(HAIRSHADE_BINARY_DIR) + "/golden_failures");
}

TEST(ImageMeasures, BlockAverageAndCoveredFraction) {
    Image im(5, 4, 3); // blocks of 2: 2 x 2 of them, the last column left out
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 5; ++x) im.at(x, y, 1) = float(x + 10 * y);
    Image b = block_average(im, 2);
    ASSERT_EQ(b.width, 2);
    ASSERT_EQ(b.height, 2);
    EXPECT_FLOAT_EQ(b.at(0, 0, 1), (0.0f + 1.0f + 10.0f + 11.0f) / 4.0f);
    EXPECT_FLOAT_EQ(b.at(1, 1, 1), (22.0f + 23.0f + 32.0f + 33.0f) / 4.0f);
    EXPECT_FLOAT_EQ(b.at(1, 1, 0), 0.0f);
    EXPECT_DOUBLE_EQ(covered_fraction(im), 19.0 / 20.0); // only (0, 0) is 0 in every channel
    EXPECT_THROW(block_average(im, 0), std::invalid_argument);
}

} // namespace
} // namespace hairshade
