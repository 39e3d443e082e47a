// Golden-image assertions: reading the golden PNG, comparing, writing failure evidence or a new golden file.
#include "golden.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "input_error.h"

namespace hairshade {
namespace {

namespace fs = std::filesystem;

constexpr float difference_scale = 4.0f;
constexpr const char* regenerate_command =
    "HAIRSHADE_UPDATE_GOLDEN=1 build/bin/hairshade_gpu_tests --gtest_filter='Golden*'";

bool update_requested() {
    const char* value = std::getenv("HAIRSHADE_UPDATE_GOLDEN");
    return value && std::string(value) == "1";
}

std::string file_in(const std::string& dir, const std::string& name, const std::string& suffix) {
    return (fs::path(dir) / (name + suffix)).string();
}

bool same_shape(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.channels == b.channels;
}

void write_creating_folders(const std::string& path, const Image& image) {
    fs::create_directories(fs::path(path).parent_path());
    write_image(path, image);
}

::testing::AssertionResult update_golden(const Image& actual, const std::string& golden_path) {
    try {
        write_creating_folders(golden_path, actual);
    } catch (const std::exception& e) {
        return ::testing::AssertionFailure() << "cannot update golden image: " << e.what();
    }
    std::cout << "[golden] wrote " << golden_path << " (HAIRSHADE_UPDATE_GOLDEN=1)" << std::endl;
    return ::testing::AssertionSuccess() << "golden image " << golden_path << " updated";
}

// Writes the actual image (and the difference when the shapes agree); returns the sentence saying where.
std::string write_evidence(const Image& actual, const Image* expected, const std::string& name,
                           const std::string& failure_dir) {
    const std::string actual_path = file_in(failure_dir, name, ".actual.png");
    const std::string diff_path = file_in(failure_dir, name, ".diff.png");
    try {
        write_creating_folders(actual_path, actual);
        if (!expected || !same_shape(actual, *expected)) return "actual image written to " + actual_path;
        write_creating_folders(diff_path, difference_image(actual, *expected, difference_scale));
    } catch (const std::exception& e) {
        return std::string("could not write the failure images: ") + e.what();
    }
    return "actual image written to " + actual_path + ", difference (x4) to " + diff_path;
}

} // namespace

std::string default_golden_dir() { return (fs::path(HAIRSHADE_SOURCE_DIR) / "tests" / "golden").string(); }

std::string default_golden_failure_dir() {
    const char* override_dir = std::getenv("HAIRSHADE_GOLDEN_OUT");
    if (override_dir && *override_dir) return override_dir;
    return (fs::path(HAIRSHADE_BINARY_DIR) / "golden_failures").string();
}

::testing::AssertionResult matches_golden(const Image& actual_display_encoded, const std::string& name, float threshold,
                                          double allowed_fraction) {
    return matches_golden(actual_display_encoded, name, threshold, allowed_fraction, default_golden_dir(),
                          default_golden_failure_dir());
}

::testing::AssertionResult matches_golden(const Image& actual_display_encoded, const std::string& name, float threshold,
                                          double allowed_fraction, const std::string& golden_dir,
                                          const std::string& failure_dir) {
    const std::string golden_path = file_in(golden_dir, name, ".png");
    if (update_requested()) return update_golden(actual_display_encoded, golden_path);

    if (!fs::exists(golden_path))
        return ::testing::AssertionFailure() << "golden image " << golden_path << " is missing; "
                                             << write_evidence(actual_display_encoded, nullptr, name, failure_dir)
                                             << "; create it with: " << regenerate_command;

    Image expected;
    try {
        expected = read_image(golden_path);
    } catch (const InputError& e) {
        return ::testing::AssertionFailure() << e.what() << "; regenerate with: " << regenerate_command;
    }

    const ImageComparison comparison = compare_images(actual_display_encoded, expected, threshold, allowed_fraction);
    if (comparison.matches) return ::testing::AssertionSuccess() << "'" << name << "' " << comparison.message;
    return ::testing::AssertionFailure() << "'" << name << "' differs from " << golden_path << ": "
                                         << comparison.message << "; "
                                         << write_evidence(actual_display_encoded, &expected, name, failure_dir)
                                         << "; if the change is intended: " << regenerate_command;
}

} // namespace hairshade
