// The hair's density volume (projected fibre area per unit volume) with its mip pyramid, and a CPU sampler that filters it as GL does.
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "hair/strands.h"

namespace hairshade {

// Density = fibre projected area per unit volume: sum over the segment pieces in a voxel of
// length x 2 radius, over the voxel's volume. Units 1/length, so the optical depth tau = integral of
// density ds along a ray is the expected number of fibres crossed (fibres across the ray)
// (seed §2: the density rho whose integral Ren et al. 2010's transmittance exponentiates).
//
// Layout: cubic voxels; level 0 has `dims` voxels, x fastest, then y, then z; level l has dims >> l.
// Every level-0 dim is a multiple of 2^(levels.size() - 1), so halving rounds neither up nor down:
// the pyramid is exactly what GL expects of a 3D texture with GL_TEXTURE_MAX_LEVEL = levels.size() - 1.
// Texture coordinate uvw = (world - origin) / (dims * voxel) on every level; texel centres sit at
// (i + 0.5) / (dims >> l).
struct DensityVolume {
    glm::ivec3 dims{0};
    glm::vec3 origin{0.0f};                 // world position of the volume's lower corner (uvw = 0)
    float voxel = 1.0f;                     // level-0 voxel edge, world units
    std::vector<std::vector<float>> levels; // levels[l]: (dims >> l) voxels, each the box average of its 8 children

    int level_count() const { return int(levels.size()); }
    glm::ivec3 level_dims(int level) const { return glm::ivec3(dims.x >> level, dims.y >> level, dims.z >> level); }
    glm::vec3 extent() const { return glm::vec3(dims) * voxel; } // world size of the box
};

struct DensityOptions {
    // Voxels along the longest side of the padded box (rounded up to a multiple of the coarsest
    // level's factor); 0 = auto_density_resolution(hair).
    int resolution = 0;
    int padding = 2; // empty voxels, at least, between the hair's bounds and each face of the box
};

// The resolution rule of resolution = 0 (measured; see density_volume.cpp).
int auto_density_resolution(const StrandSet& hair);

// Splats every segment: sub-steps of at most half a voxel, each piece's length x 2 radius (radius
// interpolated along the segment) distributed trilinearly to the 8 nearest voxel centres. The padding
// keeps every weight inside the box, so the total mass sum(density) x voxel^3 equals the hair's
// sum(length x 2 radius) up to float rounding.
DensityVolume build_density_volume(const StrandSet& hair, const DensityOptions& options = {});

// textureLod(volume, uvw, level) of a GL_TEXTURE_3D holding the pyramid with GL_LINEAR_MIPMAP_LINEAR,
// GL_CLAMP_TO_BORDER and border 0: level clamped to [0, levels - 1], texel-centred trilinear within a
// level, linear between floor(level) and the next.
float sample_density(const DensityVolume& volume, glm::vec3 uvw, float level);

// Trilinear sample of one level (border 0), the building block of sample_density.
float sample_density_level(const DensityVolume& volume, int level, glm::vec3 uvw);

// Bytes held by the pyramid's values.
size_t density_bytes(const DensityVolume& volume);

// Makes sample_density(volume, ...) the C++ side of the GLSL lookup hs_density_lod (glsl/hs_transmittance.glsl)
// on this thread while the binding lives: the CPU stand-in for binding the 3D texture. Bindings nest.
class DensityBinding {
public:
    explicit DensityBinding(const DensityVolume& volume);
    ~DensityBinding();
    DensityBinding(const DensityBinding&) = delete;
    DensityBinding& operator=(const DensityBinding&) = delete;

    const DensityVolume& volume() const { return volume_; }
    size_t lookups() const { return lookups_; } // hs_density_lod calls answered through this binding
    void count_lookup() { ++lookups_; }

private:
    const DensityVolume& volume_;
    DensityBinding* previous_;
    size_t lookups_ = 0;
};

} // namespace hairshade
