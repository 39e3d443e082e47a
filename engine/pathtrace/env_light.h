// The environment as the path tracer's light: a latitude-longitude map sampled by luminance (a CDF over
// every texel of the full-resolution map), its exact pdf over solid angle, and the background view.
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "image/env_map.h"
#include "image/image.h"

namespace hairshade {

class EnvironmentLight {
public:
    // `latlong`: linear RGB, row 0 the zenith (EnvironmentMap's layout); `rotation_deg` as
    // EnvironmentMap::rotation_deg. Throws std::invalid_argument unless 2:1 RGB.
    EnvironmentLight(const Image& latlong, float rotation_deg);
    // The same light, with camera rays that miss seeing `background` instead (a latitude-longitude image in
    // world orientation, no rotation: what the raster's background pass samples, environment_background()).
    EnvironmentLight(const Image& latlong, float rotation_deg, const Image& background);

    // The light: the radiance of the texel that direction d (world, unit) falls in (piecewise constant,
    // the function sample() and pdf() are exact for).
    glm::vec3 radiance(const glm::vec3& d) const;
    // What a camera ray that misses sees: the bilinear lookup the raster's background pass makes.
    glm::vec3 background(const glm::vec3& d) const { return background_.lookup(d); }
    // Draws a direction with density proportional to luminance (texel luminance x solid angle chooses the
    // texel, then uniform over its solid angle); `pdf` over solid angle. u1, u2 in [0, 1).
    glm::vec3 sample(float u1, float u2, float& pdf) const;
    float pdf(const glm::vec3& d) const;
    // The sum of luminance x solid angle (0 for a black map, which sample() then never returns light from).
    double power() const { return power_; }

private:
    int texel_of(const glm::vec3& d, int& x, int& y) const;
    double texel_solid_angle(int y) const;

    EnvironmentMap map_, background_;
    std::vector<double> row_cdf_;   // height + 1
    std::vector<double> texel_cdf_; // height x (width + 1), per row
    std::vector<float> texel_prob_; // probability of each texel
    double power_ = 0.0;
};

} // namespace hairshade
