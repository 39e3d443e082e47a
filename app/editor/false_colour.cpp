// Per-pixel relative difference and its colour ramp.
#include "false_colour.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "glsl_mirror.h"

namespace hairshade {

namespace {

float luminance(const Image& im, int x, int y) {
    return sl::hs_luminance(glm::vec3(im.at(x, y, 0), im.at(x, y, 1), im.at(x, y, 2)));
}

bool black(const Image& im, int x, int y) {
    return im.at(x, y, 0) == 0.0f && im.at(x, y, 1) == 0.0f && im.at(x, y, 2) == 0.0f;
}

} // namespace

void false_colour(float t, float rgb[3]) {
    t = std::clamp(std::isfinite(t) ? t : 1.0f, 0.0f, 1.0f);
    // four linear pieces between blue (0), cyan, green, yellow and red (1)
    static const float stops[5][3] = {
        {0.05f, 0.1f, 0.9f}, {0.0f, 0.85f, 0.95f}, {0.1f, 0.85f, 0.1f}, {0.95f, 0.9f, 0.0f}, {0.95f, 0.05f, 0.0f}};
    float f = t * 4.0f;
    int i = std::min(3, int(f));
    float u = f - float(i);
    for (int c = 0; c < 3; ++c) rgb[c] = stops[i][c] + u * (stops[i + 1][c] - stops[i][c]);
}

ErrorView error_view(const Image& xu, const Image& reference, float full_scale) {
    if (xu.width != reference.width || xu.height != reference.height || xu.channels < 3 || reference.channels < 3)
        throw std::invalid_argument("error_view: the images differ in shape");
    ErrorView v;
    v.colours = Image(xu.width, xu.height, 3);
    double sum_ref = 0.0, sum_diff = 0.0;
    for (int y = 0; y < xu.height; ++y)
        for (int x = 0; x < xu.width; ++x)
            if (!(black(xu, x, y) && black(reference, x, y))) {
                ++v.hair_pixels;
                sum_ref += luminance(reference, x, y);
            }
    const float floor = v.hair_pixels ? float(0.05 * sum_ref / double(v.hair_pixels)) : 1.0f;
    for (int y = 0; y < xu.height; ++y)
        for (int x = 0; x < xu.width; ++x) {
            float rgb[3] = {0.12f, 0.12f, 0.12f};
            if (!(black(xu, x, y) && black(reference, x, y))) {
                float a = luminance(xu, x, y), b = luminance(reference, x, y);
                float e = std::abs(a - b) / std::max(b, std::max(floor, 1e-20f));
                v.worst = std::max(v.worst, double(e));
                sum_diff += std::abs(double(a) - double(b));
                false_colour(e / std::max(full_scale, 1e-6f), rgb);
            }
            for (int c = 0; c < 3; ++c) v.colours.at(x, y, c) = rgb[c];
        }
    v.hair_l1 = sum_ref > 0.0 ? sum_diff / sum_ref : 0.0;
    return v;
}

} // namespace hairshade
