// Latitude-longitude environment maps: reading, checking and repairing, lookup, solid angles, downsampling.
#include "image/env_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "glsl_mirror.h"
#include "input_error.h"
#include "constants.h"

namespace hairshade {
namespace {

std::string dimensions(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

// How messages name a map: its file, or a stand-in for an in-memory map without a source.
std::string name_of(const EnvironmentMap& map) { return map.source.empty() ? "environment map" : map.source; }

// The sRGB transfer function's inverse (IEC 61966-2-1).
float srgb_to_linear(float encoded) {
    if (encoded <= 0.04045f) return encoded / 12.92f;
    return float(std::pow((double(encoded) + 0.055) / 1.055, 2.4));
}

void decode_srgb(Image& image) {
    for (float& value : image.pixels) value = srgb_to_linear(value);
}

// The first three channels, or grey (1 channel, or grey + alpha) replicated to RGB.
Image rgb_of(const Image& image) {
    Image rgb(image.width, image.height, 3);
    const bool grey = image.channels < 3;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = image.at(x, y, grey ? 0 : c);
    return rgb;
}

void require_texels(const EnvironmentMap& map) {
    const Image& r = map.radiance;
    if (r.width <= 0 || r.height <= 0 || r.channels <= 0 || r.pixels.size() != size_t(r.width) * r.height * r.channels)
        throw InputError(name_of(map) + ": has no texels (" + dimensions(r.width, r.height) + "x" +
                         std::to_string(r.channels) + ")");
}

void require_two_to_one(const EnvironmentMap& map) {
    const Image& r = map.radiance;
    if (r.width != 2 * r.height)
        throw InputError(name_of(map) + " is " + dimensions(r.width, r.height) +
                         "; a latitude-longitude map is twice as wide as high");
}

void make_rgb(EnvironmentMap& map) {
    const int channels = map.radiance.channels;
    if (channels == 3) return;
    if (channels < 3)
        map.warnings.push_back(name_of(map) + ": " + std::to_string(channels) +
                               "-channel (grey) image replicated to RGB");
    map.radiance = rgb_of(map.radiance);
}

// Real HDRIs carry small negative values from compression and colour conversion (all eight Blender maps
// do: hundreds to thousands of texels, down to -0.004, about 3% of their mean). Values below zero by at
// most this fraction of the map's mean radiance are clamped to 0 with a warning; lower ones are errors.
constexpr double kSlightlyNegativeFraction = 0.05;

// Solid-angle-weighted mean over the finite values of all three channels.
double mean_finite_radiance(const EnvironmentMap& map) {
    const Image& r = map.radiance;
    double sum = 0.0, weight = 0.0;
    for (int y = 0; y < r.height; ++y) {
        const double omega = map.texel_solid_angle(y);
        for (int x = 0; x < r.width; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::isfinite(r.at(x, y, c))) {
                    sum += omega * r.at(x, y, c);
                    weight += omega;
                }
    }
    return weight > 0.0 ? sum / weight : 0.0;
}

struct TexelKinds {
    bool nan = false, infinite = false, negative = false, slightly_negative = false;
    bool bad() const { return nan || infinite || negative; }
};

TexelKinds classify(const float* rgb, float tolerance) {
    TexelKinds kinds;
    for (int c = 0; c < 3; ++c) {
        const float v = rgb[c];
        kinds.nan = kinds.nan || std::isnan(v);
        kinds.infinite = kinds.infinite || std::isinf(v);
        kinds.negative = kinds.negative || (std::isfinite(v) && v < -tolerance);
        kinds.slightly_negative = kinds.slightly_negative || (v < 0.0f && v >= -tolerance);
    }
    return kinds;
}

// Texels with at least one channel of each kind (a texel may count under several kinds), and the
// lowest slightly negative value.
struct TexelScan {
    size_t nan = 0, infinite = 0, negative = 0, slightly_negative = 0;
    float lowest_slight = 0.0f;
    size_t bad() const { return nan + infinite + negative; }
};

void clamp_slightly_negative(float* rgb, TexelScan& scan) {
    for (int c = 0; c < 3; ++c)
        if (rgb[c] < 0.0f) {
            scan.lowest_slight = std::min(scan.lowest_slight, rgb[c]);
            rgb[c] = 0.0f;
        }
}

// Counts the texels of each kind and clamps the slightly negative ones; with `repair`, sets each bad
// texel to black.
TexelScan scan_texels(Image& rgb, float tolerance, bool repair) {
    TexelScan scan;
    for (size_t i = 0; i < rgb.pixels.size(); i += 3) {
        float* texel = &rgb.pixels[i];
        const TexelKinds kinds = classify(texel, tolerance);
        scan.nan += kinds.nan;
        scan.infinite += kinds.infinite;
        scan.negative += kinds.negative;
        if (kinds.bad()) {
            if (repair) texel[0] = texel[1] = texel[2] = 0.0f;
        } else if (kinds.slightly_negative) {
            ++scan.slightly_negative;
            clamp_slightly_negative(texel, scan);
        }
    }
    return scan;
}

std::string bad_texel_counts(const TexelScan& scan) {
    return std::to_string(scan.nan) + " NaN, " + std::to_string(scan.infinite) + " infinite and " +
           std::to_string(scan.negative) + " negative texels";
}

std::string general(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

std::string percent_of_mean(double mean) {
    return general(100.0 * kSlightlyNegativeFraction) + "% of the mean radiance " + general(mean);
}

void check_texel_values(EnvironmentMap& map, RepairPolicy policy) {
    const bool repair = policy == RepairPolicy::Repair;
    const double mean = mean_finite_radiance(map);
    const float tolerance = float(kSlightlyNegativeFraction * std::max(0.0, mean));
    const size_t texels = size_t(map.radiance.width) * map.radiance.height;
    Image checked = map.radiance; // so that a rejected map is left as it was
    const TexelScan scan = scan_texels(checked, tolerance, repair);
    if (scan.bad() > 0 && !repair)
        throw InputError(name_of(map) + ": " + bad_texel_counts(scan) + " (of " + std::to_string(texels) +
                         "; negative: below -" + general(tolerance) + ", " + percent_of_mean(mean) +
                         "); to set them to 0 instead, give fit-env --repair, or a scene lights.repair: true "
                         "(--set lights.repair=true)");
    map.radiance = std::move(checked);
    if (scan.bad() > 0) map.warnings.push_back(name_of(map) + ": repaired " + bad_texel_counts(scan) + " (set to 0)");
    if (scan.slightly_negative > 0)
        map.warnings.push_back(name_of(map) + ": clamped " + std::to_string(scan.slightly_negative) +
                               " slightly negative texels to 0 (lowest " + general(scan.lowest_slight) + ", within " +
                               percent_of_mean(mean) + ")");
}

// Bilinear interpolation weights along one axis: texel i0 and i0 + 1, weight of the second.
struct Span {
    int i0;
    float t;
};

Span span_of(float texel_coordinate) {
    const float below = std::floor(texel_coordinate);
    return {int(below), texel_coordinate - below};
}

int wrap(int x, int width) { return ((x % width) + width) % width; }

// Texel (x, y) with longitude wrapped and rows beyond a pole continued on the far side of it.
glm::vec3 texel_across_poles(const Image& r, int x, int y) {
    if (y < 0) {
        y = -1 - y;
        x += r.width / 2;
    } else if (y >= r.height) {
        y = 2 * r.height - 1 - y;
        x += r.width / 2;
    }
    x = wrap(x, r.width);
    return glm::vec3(r.at(x, y, 0), r.at(x, y, 1), r.at(x, y, 2));
}

// Cosine of the polar angle of row edge y (0 the zenith, height the nadir).
double cos_row_edge(int y, int height) { return std::cos(kPi * double(y) / double(height)); }

// Length of the overlap of [a0, a1] and [b0, b1].
double overlap(double a0, double a1, double b0, double b1) {
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

// Resamples each row to `width` texels: texel X is the mean of the source over [X, X + 1) / width of
// the longitude, each source texel weighted by its overlap with that span.
Image resample_longitude(const Image& source, int width) {
    Image out(width, source.height, 3);
    const double scale = double(source.width) / double(width); // source texels per output texel
    for (int y = 0; y < source.height; ++y)
        for (int X = 0; X < width; ++X) {
            const double begin = X * scale, end = (X + 1) * scale;
            double sum[3] = {0.0, 0.0, 0.0};
            for (int x = int(std::floor(begin)); x < int(std::ceil(end)) && x < source.width; ++x) {
                const double w = overlap(begin, end, x, x + 1);
                for (int c = 0; c < 3; ++c) sum[c] += w * source.at(x, y, c);
            }
            for (int c = 0; c < 3; ++c) out.at(X, y, c) = float(sum[c] / scale);
        }
    return out;
}

// Resamples each column to `height` texels, each source row weighted by the solid angle it shares with
// the output row (its overlap in cos theta), so that the sum of L d omega is kept.
Image resample_latitude(const Image& source, int height) {
    Image out(source.width, height, 3);
    for (int Y = 0; Y < height; ++Y) {
        const double top = cos_row_edge(Y, height), bottom = cos_row_edge(Y + 1, height);
        std::vector<double> sum(size_t(source.width) * 3, 0.0);
        for (int y = 0; y < source.height; ++y) {
            const double w = overlap(cos_row_edge(y + 1, source.height), cos_row_edge(y, source.height), bottom, top);
            if (w == 0.0) continue;
            for (int x = 0; x < source.width; ++x)
                for (int c = 0; c < 3; ++c) sum[size_t(x) * 3 + c] += w * source.at(x, y, c);
        }
        for (int x = 0; x < source.width; ++x)
            for (int c = 0; c < 3; ++c) out.at(x, Y, c) = float(sum[size_t(x) * 3 + c] / (top - bottom));
    }
    return out;
}

} // namespace

glm::vec3 rotate_about_y(const glm::vec3& d, float degrees) {
    if (degrees == 0.0f) return d;
    const double a = double(degrees) * kPi / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    return glm::vec3(float(c * d.x + s * d.z), d.y, float(-s * d.x + c * d.z));
}

glm::vec3 EnvironmentMap::lookup(const glm::vec3& d) const {
    if (!(glm::dot(d, d) > 0.0f) || !std::isfinite(glm::dot(d, d))) return glm::vec3(0.0f);
    const glm::vec2 uv = sl::hs_equirect_uv(rotate_about_y(glm::normalize(d), -rotation_deg));
    const Span sx = span_of(uv.x * float(radiance.width) - 0.5f);
    const Span sy = span_of(uv.y * float(radiance.height) - 0.5f);
    const glm::vec3 top =
        glm::mix(texel_across_poles(radiance, sx.i0, sy.i0), texel_across_poles(radiance, sx.i0 + 1, sy.i0), sx.t);
    const glm::vec3 bottom = glm::mix(texel_across_poles(radiance, sx.i0, sy.i0 + 1),
                                      texel_across_poles(radiance, sx.i0 + 1, sy.i0 + 1), sx.t);
    return glm::mix(top, bottom, sy.t);
}

double EnvironmentMap::texel_solid_angle(int y) const {
    return 2.0 * kPi / double(radiance.width) *
           (cos_row_edge(y, radiance.height) - cos_row_edge(y + 1, radiance.height));
}

glm::vec3 EnvironmentMap::texel_direction(int x, int y) const {
    const glm::vec2 uv((float(x) + 0.5f) / float(radiance.width), (float(y) + 0.5f) / float(radiance.height));
    return rotate_about_y(sl::hs_equirect_direction(uv), rotation_deg);
}

void check_environment_map(EnvironmentMap& map, RepairPolicy policy) {
    require_texels(map);
    require_two_to_one(map);
    make_rgb(map);
    check_texel_values(map, policy);
}

EnvironmentMap load_environment_map(const std::string& path, RepairPolicy policy) {
    ImageFileInfo info;
    EnvironmentMap map;
    map.radiance = read_image(path, &info);
    map.source = path;
    if (!info.floating_point) {
        decode_srgb(map.radiance);
        map.warnings.push_back(name_of(map) + ": " + std::to_string(info.bits_per_channel) +
                               "-bit image taken as sRGB-encoded");
    }
    check_environment_map(map, policy);
    return map;
}

EnvironmentMap downsample(const EnvironmentMap& map, int width) {
    if (width < 2 || width % 2 != 0 || width > map.radiance.width)
        throw InputError(name_of(map) + ": cannot downsample a " + dimensions(map.radiance.width, map.radiance.height) +
                         " map to width " + std::to_string(width) + " (even, 2 .. " +
                         std::to_string(map.radiance.width) + ")");
    EnvironmentMap out;
    out.radiance = resample_latitude(resample_longitude(rgb_of(map.radiance), width), width / 2);
    out.rotation_deg = map.rotation_deg;
    out.source = name_of(map) + " (downsampled to " + dimensions(width, width / 2) + ")";
    out.warnings = map.warnings;
    return out;
}

} // namespace hairshade
