// Float images in memory and their files: reading and atomic writing through OpenImageIO, and comparison.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace hairshade {

// Interleaved float pixels, row 0 at the top of the picture.
struct Image {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<float> pixels; // width * height * channels

    Image() = default;
    Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(size_t(w) * h * c, 0.0f) {}
    float& at(int x, int y, int c) { return pixels[(size_t(y) * width + x) * channels + c]; }
    float at(int x, int y, int c) const { return pixels[(size_t(y) * width + x) * channels + c]; }
};

// Reads any file OpenImageIO reads as float (8-bit files give values in [0, 1], not linearised).
// Throws InputError naming the file and OIIO's reason for a missing, unreadable or corrupt file.
Image read_image(const std::string& path);

// What a file stores, as opposed to the floats read_image returns.
struct ImageFileInfo {
    std::string format;          // OpenImageIO's format name: "openexr", "png", "hdr", ...
    int bits_per_channel = 0;    // of the stored samples: 8, 16, 32, ...
    bool floating_point = false; // half, float or double samples (else integer, e.g. 8-bit PNG)
};
// read_image, and (when info is not null) what the file stores.
Image read_image(const std::string& path, ImageFileInfo* info);

// Writes by extension: .png as 8-bit (the values must already be display-encoded; clamped to [0, 1]
// and rounded), .exr as 32-bit float (linear, all channels). The file is written to a temporary name
// in the same directory and renamed when complete, so a failure leaves no partial file. Throws
// InputError for an unknown extension or an unwritable location.
void write_image(const std::string& path, const Image& image);

// Display-encoded values to the 8 bits write_image's PNG stores: clamped to [0, 1] (NaN as 0), rounded.
std::vector<unsigned char> quantized_8bit(const std::vector<float>& pixels);

// Two-level comparison: a channel fails when |a - b| > threshold; the images match when the fraction
// of pixels with any failing channel is at most allowed_fraction. Sizes or channel counts that differ
// never match (and are said so in `message`). Equal values (NaN on both
// sides included) differ by 0; any other NaN or infinite difference counts as an infinite error.
struct ImageComparison {
    bool same_shape = false;
    double max_error = 0.0;
    double mean_error = 0.0;
    size_t failing_pixels = 0;
    size_t total_pixels = 0;
    bool matches = false;
    std::string message; // one line: sizes, max, mean, failing count and fraction against the allowance
};
ImageComparison compare_images(const Image& actual, const Image& expected, float threshold, double allowed_fraction);

// Relative differences of `a` from `b` over all pixels and channels: sum |a - b| / sum |b| (L1) and
// sqrt(sum (a - b)^2 / sum b^2) (RMS). Shapes must match (std::invalid_argument otherwise).
struct RelativeDifference {
    double l1 = 0.0;
    double rms = 0.0;
};
RelativeDifference relative_difference(const Image& a, const Image& b);

// |a - b| per channel times `scale`, clamped to [0, 1] (NaN differences give 1), for writing next to a
// failed comparison. Throws std::invalid_argument when the shapes differ.
Image difference_image(const Image& a, const Image& b, float scale);

// Means of b x b pixel blocks (the last partial row and column of blocks left out): the scale at which
// a noisy image (a subset of strands, level of detail) is compared with another.
Image block_average(const Image& image, int b);

// The sum of every channel of every pixel (linear images: their total, for ratios of images).
double image_sum(const Image& image);

// The fraction of pixels with a positive sum over their channels (the hair's coverage with no background).
double covered_fraction(const Image& image);

} // namespace hairshade
