// The environment light: luminance CDF over the full-resolution latitude-longitude map.
#include "pathtrace/env_light.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "glsl_mirror.h"

namespace hairshade {

namespace {
constexpr double kPiD = 3.14159265358979323846;

// The first index i in [0, n) with cdf[i + 1] > u (cdf non-decreasing, cdf[0] = 0, cdf[n] = 1).
int find_interval(const double* cdf, int n, double u) {
    const double* it = std::upper_bound(cdf + 1, cdf + n + 1, u);
    return std::clamp(int(it - cdf) - 1, 0, n - 1);
}
} // namespace

EnvironmentLight::EnvironmentLight(const Image& latlong, float rotation_deg) {
    if (latlong.channels != 3 || latlong.width != 2 * latlong.height || latlong.height < 1)
        throw std::invalid_argument("EnvironmentLight: a 2:1 RGB latitude-longitude image is needed");
    map_.radiance = latlong;
    map_.rotation_deg = rotation_deg;
    background_ = map_;
    const int w = latlong.width, h = latlong.height;
    row_cdf_.assign(size_t(h) + 1, 0.0);
    texel_cdf_.assign(size_t(h) * size_t(w + 1), 0.0);
    texel_prob_.assign(size_t(w) * size_t(h), 0.0f);
    for (int y = 0; y < h; ++y) {
        double* row = &texel_cdf_[size_t(y) * size_t(w + 1)];
        const double omega = texel_solid_angle(y);
        for (int x = 0; x < w; ++x) {
            glm::vec3 c(latlong.at(x, y, 0), latlong.at(x, y, 1), latlong.at(x, y, 2));
            row[x + 1] = row[x] + std::max(double(sl::hs_luminance(c)), 0.0) * omega;
        }
        row_cdf_[size_t(y) + 1] = row_cdf_[size_t(y)] + row[w];
    }
    power_ = row_cdf_[size_t(h)];
    for (int y = 0; y < h; ++y) {
        double* row = &texel_cdf_[size_t(y) * size_t(w + 1)];
        for (int x = 0; x < w; ++x)
            if (power_ > 0.0) texel_prob_[size_t(y) * size_t(w) + size_t(x)] = float((row[x + 1] - row[x]) / power_);
        const double total = row[w];
        for (int x = 1; x <= w; ++x) row[x] = total > 0.0 ? row[x] / total : double(x) / double(w);
        row_cdf_[size_t(y) + 1] = power_ > 0.0 ? row_cdf_[size_t(y) + 1] / power_ : double(y + 1) / double(h);
    }
    row_cdf_[size_t(h)] = 1.0;
}

EnvironmentLight::EnvironmentLight(const Image& latlong, float rotation_deg, const Image& background)
    : EnvironmentLight(latlong, rotation_deg) {
    if (background.channels != 3 || background.width != 2 * background.height || background.height < 1)
        throw std::invalid_argument("EnvironmentLight: the background must be a 2:1 RGB latitude-longitude image");
    background_.radiance = background;
    background_.rotation_deg = 0.0f;
}

double EnvironmentLight::texel_solid_angle(int y) const { return map_.texel_solid_angle(y); }

int EnvironmentLight::texel_of(const glm::vec3& d_world, int& x, int& y) const {
    const glm::vec3 d = rotate_about_y(d_world, -map_.rotation_deg); // the map's frame
    const glm::vec2 uv = sl::hs_equirect_uv(glm::normalize(d));
    const int w = map_.radiance.width, h = map_.radiance.height;
    x = std::clamp(int(std::floor(uv.x * float(w))), 0, w - 1);
    y = std::clamp(int(std::floor(uv.y * float(h))), 0, h - 1);
    return y * w + x;
}

glm::vec3 EnvironmentLight::radiance(const glm::vec3& d) const {
    int x, y;
    texel_of(d, x, y);
    return glm::vec3(map_.radiance.at(x, y, 0), map_.radiance.at(x, y, 1), map_.radiance.at(x, y, 2));
}

float EnvironmentLight::pdf(const glm::vec3& d) const {
    if (power_ <= 0.0) return 0.0f;
    int x, y;
    const int i = texel_of(d, x, y);
    return float(double(texel_prob_[size_t(i)]) / texel_solid_angle(y));
}

glm::vec3 EnvironmentLight::sample(float u1, float u2, float& pdf) const {
    const int w = map_.radiance.width, h = map_.radiance.height;
    const int y = find_interval(row_cdf_.data(), h, double(u1));
    const double row_lo = row_cdf_[size_t(y)], row_hi = row_cdf_[size_t(y) + 1];
    const double v = row_hi > row_lo ? (double(u1) - row_lo) / (row_hi - row_lo) : 0.5; // reused within the row
    const double* row = &texel_cdf_[size_t(y) * size_t(w + 1)];
    const int x = find_interval(row, w, double(u2));
    const double u = row[x + 1] > row[x] ? (double(u2) - row[x]) / (row[x + 1] - row[x]) : 0.5;
    // uniform over the texel's solid angle: longitude linear, cos(polar angle) linear
    const double phi = ((double(x) + u) / double(w) - 0.5) * 2.0 * kPiD;
    const double cos_top = std::cos(kPiD * double(y) / double(h)),
                 cos_bottom = std::cos(kPiD * double(y + 1) / double(h));
    const double cos_t = cos_top + (cos_bottom - cos_top) * std::clamp(v, 0.0, 1.0);
    const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
    // hs_equirect_direction's mapping
    const glm::vec3 d_map(float(sin_t * std::sin(phi)), float(cos_t), float(-sin_t * std::cos(phi)));
    pdf = power_ > 0.0 ? float(double(texel_prob_[size_t(y) * size_t(w) + size_t(x)]) / texel_solid_angle(y)) : 0.0f;
    return rotate_about_y(d_map, map_.rotation_deg);
}

} // namespace hairshade
