// The environment as images and directions: a latitude-longitude image of a radiance function, and the
// cube-map directions with solid angles that the reference method sums over.
#include "image/env_sampling.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "glsl_mirror.h"
#include "image/env_map.h"
#include "input_error.h"

namespace hairshade {

Image equirect_image(const std::function<glm::vec3(const glm::vec3&)>& radiance, int width, int height) {
    Image img(width, height, 3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::vec3 sum(0.0f);
            for (int sy = 0; sy < 2; ++sy)
                for (int sx = 0; sx < 2; ++sx) {
                    glm::vec2 uv((float(x) + 0.25f + 0.5f * float(sx)) / float(width),
                                 (float(y) + 0.25f + 0.5f * float(sy)) / float(height));
                    sum += radiance(sl::hs_equirect_direction(uv));
                }
            for (int c = 0; c < 3; ++c) img.at(x, y, c) = 0.25f * sum[c];
        }
    return img;
}

namespace {

// Solid angle of the cube-face rectangle [0, s] x [0, t] at unit distance, and of [a, b] x [c, d].
double corner_solid_angle(double s, double t) { return std::atan2(s * t, std::sqrt(s * s + t * t + 1.0)); }
double rect_solid_angle(double a, double b, double c, double d) {
    return corner_solid_angle(b, d) - corner_solid_angle(a, d) - corner_solid_angle(b, c) + corner_solid_angle(a, c);
}

glm::vec3 cube_direction(int face, double s, double t) {
    glm::dvec3 d;
    switch (face) {
    case 0:
        d = {1.0, t, -s};
        break;
    case 1:
        d = {-1.0, t, s};
        break;
    case 2:
        d = {s, 1.0, -t};
        break;
    case 3:
        d = {s, -1.0, t};
        break;
    case 4:
        d = {s, t, 1.0};
        break;
    default:
        d = {-s, t, -1.0};
        break;
    }
    return glm::vec3(glm::normalize(d));
}

} // namespace

std::vector<EnvDirection> cube_directions(const std::function<glm::vec3(const glm::vec3&)>& radiance, int count) {
    if (count < 6 || count > 6 * 512 * 512)
        throw InputError("reference directions must be 6 .. 1572864 (got " + std::to_string(count) + ")");
    int n = std::max(1, int(std::lround(std::sqrt(double(count) / 6.0))));
    std::vector<EnvDirection> out;
    out.reserve(size_t(6) * n * n);
    for (int face = 0; face < 6; ++face)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                double a = -1.0 + 2.0 * i / n, b = -1.0 + 2.0 * (i + 1) / n;
                double c = -1.0 + 2.0 * j / n, d = -1.0 + 2.0 * (j + 1) / n;
                glm::vec3 mean(0.0f);
                for (int sj = 0; sj < 3; ++sj)
                    for (int si = 0; si < 3; ++si)
                        mean += radiance(
                            cube_direction(face, a + (b - a) * (si + 0.5) / 3.0, c + (d - c) * (sj + 0.5) / 3.0));
                mean /= 9.0f;
                out.push_back(
                    {cube_direction(face, 0.5 * (a + b), 0.5 * (c + d)), mean * float(rect_solid_angle(a, b, c, d))});
            }
    return out;
}

namespace {

// The cube face and texel (i, j) of n x n a face that direction d falls in (cube_direction's inverse).
int cube_bin(const glm::vec3& d, int n) {
    glm::vec3 a = glm::abs(d);
    int face;
    double s, t;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x > 0 ? 0 : 1;
        s = (d.x > 0 ? -d.z : d.z) / a.x, t = d.y / a.x;
    } else if (a.y >= a.z) {
        face = d.y > 0 ? 2 : 3;
        s = d.x / a.y, t = (d.y > 0 ? -d.z : d.z) / a.y;
    } else {
        face = d.z > 0 ? 4 : 5;
        s = (d.z > 0 ? d.x : -d.x) / a.z, t = d.y / a.z;
    }
    int i = std::clamp(int((s + 1.0) * 0.5 * n), 0, n - 1), j = std::clamp(int((t + 1.0) * 0.5 * n), 0, n - 1);
    return (face * n + j) * n + i;
}

} // namespace

std::vector<EnvDirection> cube_directions(const EnvironmentMap& map, int count) {
    std::vector<EnvDirection> out = cube_directions([](const glm::vec3&) { return glm::vec3(0.0f); }, count);
    int n = int(std::lround(std::sqrt(double(out.size()) / 6.0)));
    std::vector<glm::dvec3> power(out.size(), glm::dvec3(0.0));
    const Image& img = map.radiance;
    for (int y = 0; y < img.height; ++y) {
        double omega = map.texel_solid_angle(y);
        for (int x = 0; x < img.width; ++x) {
            glm::dvec3 L(img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2));
            power[size_t(cube_bin(map.texel_direction(x, y), n))] += L * omega;
        }
    }
    for (size_t k = 0; k < out.size(); ++k) out[k].radiance_solid_angle = glm::vec3(power[k]);
    return out;
}

} // namespace hairshade
