// Image reading and atomic writing through OpenImageIO, and the two-level image comparison.
#include "image/image.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "input_error.h"
#include "io/atomic_file.h"
#include "io/file_names.h"

namespace hairshade {
namespace {

namespace fs = std::filesystem;

// OIIO joins several messages with newlines; keep the InputError text on one line.
std::string one_line(const std::string& text) {
    std::string line;
    for (char ch : text) {
        if (ch != '\n')
            line += ch;
        else if (!line.empty() && line.back() != ' ')
            line += "; ";
    }
    while (!line.empty() && (line.back() == ' ' || line.back() == ';')) line.pop_back();
    return line.empty() ? "unknown OpenImageIO error" : line;
}

[[noreturn]] void fail_reading(const std::string& path, const std::string& reason) {
    throw InputError("cannot read image '" + path + "': " + one_line(reason));
}

[[noreturn]] void fail_writing(const std::string& path, const std::string& reason) {
    throw InputError("cannot write image '" + path + "': " + one_line(reason));
}

// Keep colour and alpha exactly as stored: no premultiplication on read or write.
OIIO::ImageSpec unassociated_alpha_config() {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    return config;
}

void require_existing_file(const std::string& path) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status)) fail_reading(path, "no such file");
    if (fs::is_directory(status)) fail_reading(path, "is a directory");
}

void require_plain_2d(const std::string& path, const OIIO::ImageSpec& spec) {
    if (spec.width <= 0 || spec.height <= 0 || spec.depth != 1 || spec.nchannels <= 0)
        fail_reading(path, "image has no pixels (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                               "x" + std::to_string(spec.nchannels) + ")");
}

ImageFileInfo file_info(const OIIO::ImageInput& input) {
    const OIIO::TypeDesc format = input.spec().format;
    ImageFileInfo info;
    info.format = input.format_name();
    info.bits_per_channel = int(format.size() * 8);
    info.floating_point = format.is_floating_point();
    return info;
}

enum class FileKind { png, exr };

FileKind kind_from_extension(const std::string& path) {
    const std::string extension = lower_extension(path);
    if (extension == ".png") return FileKind::png;
    if (extension == ".exr") return FileKind::exr;
    fail_writing(path, "unsupported extension '" + fs::path(path).extension().string() +
                           "' (supported: .png as 8-bit, .exr as 32-bit float)");
}

void require_writable_shape(const std::string& path, const Image& image, FileKind kind) {
    if (image.width <= 0 || image.height <= 0 || image.channels <= 0)
        fail_writing(path, "image has no pixels (" + std::to_string(image.width) + "x" + std::to_string(image.height) +
                               "x" + std::to_string(image.channels) + ")");
    if (image.pixels.size() != size_t(image.width) * image.height * image.channels)
        fail_writing(path, "pixel buffer holds " + std::to_string(image.pixels.size()) +
                               " values, not width*height*channels");
    if (kind == FileKind::png && image.channels > 4)
        fail_writing(path, "PNG holds 1 to 4 channels, not " + std::to_string(image.channels));
}

// OIIO's PNG writer does not say why a file cannot be created; name the commonest reason ourselves.
void require_existing_directory(const std::string& path) {
    const fs::path dir = fs::path(path).parent_path();
    std::error_code ec;
    if (!dir.empty() && !fs::is_directory(dir, ec))
        fail_writing(path, "directory '" + dir.string() + "' does not exist");
}

// Grey, grey+alpha, RGB and RGBA: alpha is named so both formats keep it as alpha.
std::vector<std::string> channel_names(int channels) {
    switch (channels) {
    case 1:
        return {"Y"};
    case 2:
        return {"Y", "A"};
    case 3:
        return {"R", "G", "B"};
    case 4:
        return {"R", "G", "B", "A"};
    default:
        break;
    }
    std::vector<std::string> names;
    for (int c = 0; c < channels; ++c) names.push_back("channel" + std::to_string(c));
    return names;
}

OIIO::ImageSpec output_spec(const Image& image, FileKind kind) {
    OIIO::ImageSpec spec(image.width, image.height, image.channels,
                         kind == FileKind::png ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
    spec.channelnames = channel_names(image.channels);
    spec.alpha_channel = (image.channels == 2 || image.channels == 4) ? image.channels - 1 : -1;
    spec.attribute("oiio:UnassociatedAlpha", 1);
    return spec;
}

// Display-encoded value to 8 bits: clamp to [0, 1] (NaN as 0) and round to nearest.
uint8_t to_8bit(float value) {
    if (!(value > 0.0f)) return 0;
    if (value >= 1.0f) return 255;
    return uint8_t(std::lround(value * 255.0f));
}

} // namespace

std::vector<uint8_t> quantized_8bit(const std::vector<float>& pixels) {
    std::vector<uint8_t> bytes(pixels.size());
    std::transform(pixels.begin(), pixels.end(), bytes.begin(), to_8bit);
    return bytes;
}

namespace {

// Encodes `image` through `output`, opened on `file` (a path, or a name for a memory proxy).
void encode_pixels(OIIO::ImageOutput& output, const std::string& final_path, const std::string& file,
                   const Image& image, FileKind kind) {
    if (!output.open(file, output_spec(image, kind))) fail_writing(final_path, output.geterror());
    bool written = false;
    if (kind == FileKind::png) {
        const std::vector<uint8_t> bytes = quantized_8bit(image.pixels);
        written = output.write_image(OIIO::TypeDesc::UINT8, bytes.data());
    } else {
        written = output.write_image(OIIO::TypeDesc::FLOAT, image.pixels.data());
    }
    const bool closed = output.close();
    if (!written || !closed || output.has_error()) fail_writing(final_path, output.geterror());
}

// The encoded file in memory, or false where the format's writer cannot write to memory.
bool encode_in_memory(const std::string& path, const Image& image, FileKind kind, std::string& bytes) {
    std::vector<unsigned char> buffer;
    OIIO::Filesystem::IOVecOutput proxy(buffer);
    auto output = OIIO::ImageOutput::create(path, &proxy);
    if (!output) fail_writing(path, OIIO::geterror());
    if (!output->supports("ioproxy")) return false;
    encode_pixels(*output, path, path, image, kind);
    bytes.assign(buffer.begin(), buffer.end());
    return true;
}

void write_through_temporary(const std::string& path, const Image& image, FileKind kind) {
    TemporaryFile temporary(temporary_sibling(path));
    auto output = OIIO::ImageOutput::create(temporary.path());
    if (!output) fail_writing(path, OIIO::geterror());
    encode_pixels(*output, path, temporary.path(), image, kind);
    if (std::rename(temporary.path().c_str(), path.c_str()) != 0)
        fail_writing(path, std::string("cannot rename the temporary file: ") + std::strerror(errno));
    temporary.commit();
}

struct Shape {
    int width, height, channels;
};

std::string shape_text(const Shape& s) {
    return std::to_string(s.width) + "x" + std::to_string(s.height) + "x" + std::to_string(s.channels);
}

bool same_shape(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.channels == b.channels && a.pixels.size() == b.pixels.size();
}

// Equal values (the same infinity, or NaN on both sides) differ by 0; any other NaN or infinite
// difference counts as the worst error possible.
double channel_error(float a, float b) {
    if (a == b || (std::isnan(a) && std::isnan(b))) return 0.0;
    const double error = std::fabs(double(a) - double(b));
    return std::isfinite(error) ? error : HUGE_VAL;
}

std::string fixed(double value, int decimals) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

std::string comparison_message(const Image& actual, const ImageComparison& r, float threshold,
                               double allowed_fraction) {
    const double failing_fraction = r.total_pixels ? double(r.failing_pixels) / double(r.total_pixels) : 0.0;
    return std::to_string(actual.width) + "x" + std::to_string(actual.height) + ": max " + fixed(r.max_error, 4) +
           ", mean " + fixed(r.mean_error, 4) + ", " + std::to_string(r.failing_pixels) + " of " +
           std::to_string(r.total_pixels) + " pixels (" + fixed(100.0 * failing_fraction, 2) + "%) over " +
           fixed(threshold, 4) + " (allowed " + fixed(100.0 * allowed_fraction, 2) + "%)";
}

} // namespace

Image read_image(const std::string& path) { return read_image(path, nullptr); }

Image read_image(const std::string& path, ImageFileInfo* info) {
    require_existing_file(path);
    const OIIO::ImageSpec config = unassociated_alpha_config();
    auto input = OIIO::ImageInput::open(path, &config);
    if (!input) fail_reading(path, OIIO::geterror());
    const OIIO::ImageSpec& spec = input->spec();
    require_plain_2d(path, spec);
    if (info) *info = file_info(*input);
    Image image(spec.width, spec.height, spec.nchannels);
    const bool read = input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data());
    if (!read || input->has_error()) fail_reading(path, input->geterror());
    input->close();
    return image;
}

// Encoded in memory and written by write_file_atomically, so that a process killed meanwhile leaves the old file
// and no temporary (both formats' writers take a memory proxy in OpenImageIO 2.4; the named temporary remains for
// a writer that does not).
void write_image(const std::string& path, const Image& image) {
    const FileKind kind = kind_from_extension(path);
    require_writable_shape(path, image, kind);
    require_existing_directory(path);
    std::string bytes;
    if (encode_in_memory(path, image, kind, bytes)) {
        write_file_atomically(path, bytes, "cannot write image");
    } else {
        write_through_temporary(path, image, kind);
    }
}

ImageComparison compare_images(const Image& actual, const Image& expected, float threshold, double allowed_fraction) {
    ImageComparison result;
    result.same_shape = same_shape(actual, expected);
    if (!result.same_shape) {
        result.message = "shapes differ: actual " + shape_text({actual.width, actual.height, actual.channels}) +
                         ", expected " + shape_text({expected.width, expected.height, expected.channels});
        return result;
    }
    result.total_pixels = size_t(actual.width) * actual.height;
    const size_t channels = size_t(actual.channels);
    double error_sum = 0.0;
    for (size_t pixel = 0; pixel < result.total_pixels; ++pixel) {
        bool pixel_fails = false;
        for (size_t c = 0; c < channels; ++c) {
            const size_t i = pixel * channels + c;
            const double error = channel_error(actual.pixels[i], expected.pixels[i]);
            result.max_error = std::max(result.max_error, error);
            error_sum += error;
            pixel_fails = pixel_fails || error > threshold;
        }
        if (pixel_fails) ++result.failing_pixels;
    }
    const size_t values = actual.pixels.size();
    result.mean_error = values ? error_sum / double(values) : 0.0;
    const double failing_fraction =
        result.total_pixels ? double(result.failing_pixels) / double(result.total_pixels) : 0.0;
    result.matches = failing_fraction <= allowed_fraction;
    result.message = comparison_message(actual, result, threshold, allowed_fraction);
    return result;
}

Image difference_image(const Image& a, const Image& b, float scale) {
    if (!same_shape(a, b))
        throw std::invalid_argument("difference_image: shapes differ (" + shape_text({a.width, a.height, a.channels}) +
                                    " vs " + shape_text({b.width, b.height, b.channels}) + ")");
    Image difference(a.width, a.height, a.channels);
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        const double scaled = channel_error(a.pixels[i], b.pixels[i]) * scale;
        difference.pixels[i] = scaled > 0.0 ? float(std::min(scaled, 1.0)) : 0.0f;
    }
    return difference;
}

RelativeDifference relative_difference(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw std::invalid_argument("relative_difference: the images' shapes differ");
    double diff = 0.0, base = 0.0, diff2 = 0.0, base2 = 0.0;
    for (size_t i = 0; i < b.pixels.size(); ++i) {
        double d = double(a.pixels[i]) - b.pixels[i], v = b.pixels[i];
        diff += std::abs(d), base += std::abs(v), diff2 += d * d, base2 += v * v;
    }
    return {diff / std::max(base, 1e-30), std::sqrt(diff2 / std::max(base2, 1e-30))};
}

Image block_average(const Image& image, int b) {
    if (b < 1) throw std::invalid_argument("block_average: the block size must be at least 1");
    Image out(image.width / b, image.height / b, image.channels);
    const float weight = 1.0f / float(b * b);
    for (int y = 0; y < out.height * b; ++y)
        for (int x = 0; x < out.width * b; ++x)
            for (int c = 0; c < image.channels; ++c) out.at(x / b, y / b, c) += weight * image.at(x, y, c);
    return out;
}

double image_sum(const Image& image) {
    double s = 0.0;
    for (float v : image.pixels) s += v;
    return s;
}

double covered_fraction(const Image& image) {
    const size_t n = size_t(image.width) * image.height;
    size_t covered = 0;
    for (size_t i = 0; i < n; ++i) {
        float sum = 0.0f;
        for (int c = 0; c < image.channels; ++c) sum += image.pixels[i * image.channels + c];
        if (sum > 0.0f) ++covered;
    }
    return n ? double(covered) / double(n) : 0.0;
}

} // namespace hairshade
