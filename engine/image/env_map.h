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
    Image radiance; // linear RGB, width = 2 height, row 0 the zenith (glsl/hs_display.glsl's mapping)
    // About +y, applied on lookup: a direction d sees the map at R(-rotation) d, R the right-handed
    // rotation about +y. So a positive angle turns the map counterclockwise seen from above: with 90,
    // what the unrotated map shows straight ahead (-z) is seen to the left (-x), and +x is seen at -z.
    float rotation_deg = 0.0f;
    std::string source;                // the file, or a description
    std::vector<std::string> warnings; // each "<source>: ...", e.g. "8-bit image taken as sRGB-encoded"

    // Bilinear lookup of the radiance seen in direction d (world, y up; normalised here), wrapping in
    // longitude and continuing across the poles (black for a zero or non-finite d).
    glm::vec3 lookup(const glm::vec3& d) const;
    // Solid angle of texel row y: (2 pi / width) (cos theta_top - cos theta_bottom).
    double texel_solid_angle(int y) const;
    // Unit direction of texel (x, y)'s centre, rotation applied.
    glm::vec3 texel_direction(int x, int y) const;
};

// Reads an .exr or .hdr (or any OIIO-readable image; integer ones, e.g. 8-bit PNG, are decoded from sRGB
// with the warning "8-bit image taken as sRGB-encoded"). InputError names the file and the problem:
// missing, unreadable or corrupt, not 2:1, NaN / infinite / negative texels with their counts (unless
// policy is Repair). "Negative" means below -5% of the map's mean radiance: values from there up to 0,
// which real HDRIs carry from compression (each of the eight Blender maps has hundreds), are clamped to
// 0 under either policy, with a warning. Grey images (1 channel, or grey + alpha) are replicated to RGB
// with a warning; channels after the third (alpha) are dropped.
// Rotation about +y by `degrees`, right-handed: +x turns towards -z, -z towards -x (the map's rotation).
glm::vec3 rotate_about_y(const glm::vec3& d, float degrees);

EnvironmentMap load_environment_map(const std::string& path, RepairPolicy policy = RepairPolicy::Reject);

// Checks an in-memory map the same way (for tests and generated maps), making it RGB; Repair sets each
// bad texel to black and adds a warning with the counts.
void check_environment_map(EnvironmentMap& map, RepairPolicy policy);

// Box-filtered copy at width w (height w/2; w even, 2 .. the map's width), for fitting: each new texel
// is the solid-angle-weighted mean of the old texels it overlaps, so sum L d omega is kept.
EnvironmentMap downsample(const EnvironmentMap& map, int width);

} // namespace hairshade
