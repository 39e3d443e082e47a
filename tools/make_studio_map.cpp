// Writes data/envmaps/studio.exr: a studio with soft key, fill and rim lights over a sky-to-ground gradient.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "glsl_mirror.h"
#include "constants.h"
#include "image/env_map.h"
#include "image/image.h"

namespace {

using namespace hairshade;

constexpr int kSubsamples = 4; // per texel and axis, so that the disc edges are smooth

// A round light with a soft edge: full radiance out to `radius_deg` from `centre`, falling smoothly to
// zero over the next `edge_deg`. (World axes, y up; the default camera sits at +z looking towards -z.)
struct SoftDisc {
    glm::vec3 centre;
    float radius_deg;
    float edge_deg;
    glm::vec3 radiance;
};

const SoftDisc kLights[] = {
    {glm::normalize(glm::vec3(0.55f, 0.55f, 0.65f)),
     9.0f,
     6.0f,
     {40.0f, 36.0f, 30.0f}}, // key: warm, front right, above
    {glm::normalize(glm::vec3(-0.75f, 0.15f, 0.55f)), 16.0f, 12.0f, {2.4f, 2.8f, 3.4f}},   // fill: cool, large, left
    {glm::normalize(glm::vec3(-0.15f, 0.45f, -0.85f)), 6.0f, 4.0f, {60.0f, 60.0f, 60.0f}}, // rim: white, behind, above
};

const glm::vec3 kZenith(0.20f, 0.28f, 0.45f);
const glm::vec3 kHorizonSky(0.50f, 0.52f, 0.55f);
const glm::vec3 kHorizonGround(0.16f, 0.14f, 0.12f);
const glm::vec3 kNadir(0.05f, 0.045f, 0.04f);

float smoothstep(float edge0, float edge1, float x) {
    const float t = std::fmin(1.0f, std::fmax(0.0f, (x - edge0) / (edge1 - edge0)));
    return t * t * (3.0f - 2.0f * t);
}

float degrees_between(const glm::vec3& a, const glm::vec3& b) {
    return float(std::acos(std::fmin(1.0, std::fmax(-1.0, double(glm::dot(a, b))))) * 180.0 / kPi);
}

glm::vec3 disc_radiance(const SoftDisc& disc, const glm::vec3& d) {
    const float angle = degrees_between(disc.centre, d);
    return disc.radiance * (1.0f - smoothstep(disc.radius_deg, disc.radius_deg + disc.edge_deg, angle));
}

// Sky from the horizon (bright, grey) to the zenith (blue); ground from the horizon (warm grey) to the
// nadir (dark), blended over a few degrees about the horizon.
glm::vec3 gradient_radiance(const glm::vec3& d) {
    const float elevation = float(std::asin(std::fmin(1.0f, std::fmax(-1.0f, d.y))) * 2.0 / kPi); // -1 .. 1
    const glm::vec3 sky = glm::mix(kHorizonSky, kZenith, std::sqrt(std::fmax(0.0f, elevation)));
    const glm::vec3 ground = glm::mix(kHorizonGround, kNadir, std::sqrt(std::fmax(0.0f, -elevation)));
    return glm::mix(ground, sky, smoothstep(-0.04f, 0.04f, elevation));
}

glm::vec3 studio_radiance(const glm::vec3& d) {
    glm::vec3 sum = gradient_radiance(d);
    for (const SoftDisc& light : kLights) sum += disc_radiance(light, d);
    return sum;
}

// Each texel the mean over kSubsamples^2 directions spread evenly over it (in the map's own coordinates).
EnvironmentMap studio_map(int width) {
    EnvironmentMap map;
    map.radiance = Image(width, width / 2, 3);
    map.source = "generated studio";
    const int height = width / 2;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::vec3 sum(0.0f);
            for (int sy = 0; sy < kSubsamples; ++sy)
                for (int sx = 0; sx < kSubsamples; ++sx) {
                    const float u = (float(x) + (float(sx) + 0.5f) / kSubsamples) / float(width);
                    const float v = (float(y) + (float(sy) + 0.5f) / kSubsamples) / float(height);
                    sum += studio_radiance(sl::hs_equirect_direction(glm::vec2(u, v)));
                }
            sum /= float(kSubsamples * kSubsamples);
            for (int c = 0; c < 3; ++c) map.radiance.at(x, y, c) = sum[c];
        }
    return map;
}

double total_power(const EnvironmentMap& map, int channel) {
    double sum = 0.0;
    for (int y = 0; y < map.radiance.height; ++y)
        for (int x = 0; x < map.radiance.width; ++x) sum += map.radiance.at(x, y, channel) * map.texel_solid_angle(y);
    return sum;
}

} // namespace

int main(int argc, char** argv) {
    const std::string out = argc > 1 ? argv[1] : std::string(HAIRSHADE_DATA_DIR) + "/envmaps/studio.exr";
    const int width = argc > 2 ? std::atoi(argv[2]) : 256;
    if (argc > 3 || width < 2 || width % 2 != 0) {
        std::fprintf(stderr, "usage: hairshade_make_studio_map [OUT.exr] [WIDTH, even; default 256]\n");
        return 2;
    }
    try {
        EnvironmentMap map = studio_map(width);
        check_environment_map(map, RepairPolicy::Reject);
        write_image(out, map.radiance);
        std::printf("wrote %s: %dx%d RGB float, power (sum L d omega) %.3f %.3f %.3f\n", out.c_str(),
                    map.radiance.width, map.radiance.height, total_power(map, 0), total_power(map, 1),
                    total_power(map, 2));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hairshade_make_studio_map: %s\n", e.what());
        return 2;
    }
    return 0;
}
