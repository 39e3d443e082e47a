// Environment maps: equirectangular (latitude-longitude) HDR images read and checked, rotated about the
// vertical axis, looked up by direction, and weighted by solid angle (issue 4).
#pragma once
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "image/image.h"

namespace hairshade {

// What to do with NaN, infinite or negative texels.
enum class RepairPolicy {
    Reject, // InputError saying how many of each (the default)
    Repair  // set them to 0 and say what was repaired in `warnings`
};

struct EnvironmentMap {
    Image radiance;                 // linear RGB, width = 2 height, row 0 the zenith (glsl/hs_display.glsl's mapping)
    float rotation_deg = 0.0f;      // about +y, applied on lookup: a direction d sees the map at R(-rotation) d
    std::string source;             // the file, or a description
    std::vector<std::string> warnings; // e.g. "8-bit image taken as sRGB", "repaired 3 NaN texels"

    // Bilinear lookup of the radiance seen in direction d (unit, world, y up), wrapping in longitude.
    glm::vec3 lookup(const glm::vec3& d) const;
    // Solid angle of texel row y: (2 pi / width) (cos theta_top - cos theta_bottom).
    double texel_solid_angle(int y) const;
    // Unit direction of texel (x, y)'s centre, rotation applied.
    glm::vec3 texel_direction(int x, int y) const;
};

// Reads an .exr or .hdr (or any OIIO-readable image; 8-bit ones are decoded from sRGB with a warning).
// InputError names the file and the problem: unreadable, not 2:1, fewer than 3 channels, NaN / Inf /
// negative texels with their counts (unless policy is Repair).
EnvironmentMap load_environment_map(const std::string& path, RepairPolicy policy = RepairPolicy::Reject);

// Checks an in-memory map the same way (for tests and generated maps).
void check_environment_map(EnvironmentMap& map, RepairPolicy policy);

// Box-filtered copy at width w (height w/2), for fitting.
EnvironmentMap downsample(const EnvironmentMap& map, int width);

} // namespace hairshade
