// The hair's density volume (projected fibre area per unit volume) with its mip pyramid, and a CPU sampler that filters it as GL does.
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "hair/head_mesh.h"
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
    // The head's part of level 0 (build_density_volume with a head): its mass, sum(density) x voxel^3, which
    // the total mass holds besides the hair's sum(length x 2 radius); 0 without a head.
    double head_mass = 0.0;
    bool has_head = false;

    int level_count() const { return int(levels.size()); }
    glm::ivec3 level_dims(int level) const { return glm::ivec3(dims.x >> level, dims.y >> level, dims.z >> level); }
    glm::vec3 extent() const { return glm::vec3(dims) * voxel; } // world size of the box
};

struct DensityOptions {
    // Voxels along the longest side of the padded box (rounded up to a multiple of the coarsest
    // level's factor); 0 = auto_density_resolution(hair).
    int resolution = 0;
    int padding = 2; // empty voxels, at least, between the hair's bounds and each face of the box
    // The head, written in as opaque (kHeadCrossingsPerVoxel): the box then holds the head's bounds too, and
    // the automatic resolution grows with the box (the voxel stays about a fibre width, up to 128). Null or
    // empty: the hair alone, as before.
    const HeadMesh* head = nullptr;
};

// The head's density: a voxel wholly inside it holds this many fibres crossed per voxel length (density
// kHeadCrossingsPerVoxel / voxel), a voxel partly inside that times its inside fraction. At the default
// extinction 0.9 one voxel of head passes exp(-14.4) = 6e-7 of the light, two 3e-13: the head is opaque
// wherever the march crosses it (the mip levels average it, still opaque at every level it fills).
inline constexpr float kHeadCrossingsPerVoxel = 16.0f;

// The fraction of each voxel of the lattice (dims, origin, voxel; x fastest) inside the closed mesh: along
// 2 x 2 rows a voxel parallel to x (offset a little off the voxel's quarter points so that no row meets an
// edge or vertex of an axis-aligned mesh exactly), the crossings with the triangles sorted, inside between
// the first and the second, the third and the fourth...; each row's inside length over the voxel, averaged.
// A row with an odd count of crossings (an open mesh) drops its last one.
std::vector<float> head_inside_fraction(const HeadMesh& head, glm::ivec3 dims, glm::vec3 origin, float voxel);

// The resolution rule of resolution = 0 (measured; see density_volume.cpp).
int auto_density_resolution(const StrandSet& hair);

// Splats every segment (and with options.head the head, whose mass is kept apart in head_mass): sub-steps of at most half a voxel, each piece's length x 2 radius (radius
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
