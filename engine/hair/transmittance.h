// Effective transmittance of every SRBF light at the voxels of a grid over the hair (seed §2, Ren et al. 2010).
#pragma once
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "hair/density_volume.h"
#include "progress.h"
#include "srbf/srbf_lights.h"

namespace hairshade {

// shadow.extinction's default, sigma in T = exp(-sigma tau), tau the density's optical depth (fibres
// counted as if across the ray). A crossed fibre passes on, forwards, the light of its TT lobe:
// (1 - F)^2 exp(-2 sigma_a cos(gamma_t)) averaged over the offset h, luminance 0.18 for the default
// scene's brown hair (sigma_a = 0.54, 0.91, 1.78 per unit radius, theta_d = 0), 0.55 for blond (0.15, 0.25,
// 0.45), 0.02 for black (1.5, 2.5, 4.5); it takes 1 - 0.18 = 0.82 out of the beam (R and TRT leave it, TT
// stays within a few degrees). A fibre at angle psi to the ray is crossed sin(psi) times as often as one
// across it: over the rays of hairshade_transmittance_bench --truth the fibres really crossed were 0.70 .. 0.74
// of the density's count for three heads of hair (pi/4 = 0.79 for isotropic fibres). 0.82 x 0.72 = 0.59: 0.6.
constexpr float kDefaultShadowExtinction = 0.6f;

// Steps of one march (glsl/hs_transmittance.glsl's HS_SHADOW_MAX_STEPS, for llvmpipe's loop limit).
constexpr int kShadowMaxSteps = 64;

// Values at voxel centres: sample (x, y, z) sits at origin + (x + 0.5, y + 0.5, z + 0.5) * voxel, the
// same lattice as the density pyramid's level `density_level` (origin = the volume's origin, voxel =
// the volume's voxel x 2^density_level). The GPU samples it as a 3D texture of dims texels (one per
// light, or four lights a texel in RGBA) with GL_LINEAR and GL_CLAMP_TO_EDGE at
// uvw = (x - origin) / (dims * voxel): the voxels outside the hair's neighbourhood hold 1, every voxel
// a trilinear lookup at an occupied voxel touches (its 26 neighbours) is marched.
struct TransmittanceGrid {
    glm::ivec3 dims{0};
    glm::vec3 origin{0.0f};
    float voxel = 1.0f;
    int lights = 0;
    int density_level = 0; // the pyramid level sharing this lattice (blocks of 2^density_level level-0 voxels)
    std::vector<float>
        values; // index (voxel_index * lights + light), voxel_index = x + dims.x * (y + dims.y * z); in [0, 1]
    size_t marched_voxels = 0; // voxels occupied or next to an occupied one (the rest hold 1)

    float at(int x, int y, int z, int light) const {
        return values[(size_t(x) + size_t(dims.x) * (size_t(y) + size_t(dims.y) * size_t(z))) * size_t(lights) +
                      size_t(light)];
    }
};

struct TransmittanceOptions {
    float extinction = kDefaultShadowExtinction; // sigma >= 0
    int threads = 0;                             // 0 = every core (std::thread::hardware_concurrency)
    int max_grid = 64;                           // voxels along the longest side, 1 .. 64
    int max_steps = kShadowMaxSteps;             // per march, 1 .. 1024
};

// For every grid voxel occupied by hair or next to an occupied one, and each light j:
// T~ = exp(-sigma tau~), tau~ the optical depth towards xi_j averaged over the light's lobe by the cone
// march of glsl/hs_transmittance.glsl (half-angle srbf_cone_half_angle(lambda_j)); other voxels 1.
// Threads share the voxels; each value depends only on its voxel and light, so the result is the same
// for any thread count. `progress` (stage "transmittance"), on the calling thread, ends with 1. Throws
// InputError for bad options or lights.
TransmittanceGrid effective_transmittance(const DensityVolume& volume, const std::vector<SrbfLight>& lights,
                                          const TransmittanceOptions& options = {}, const ProgressFn& progress = {});

// exp(-extinction tau) from world_point along the unit direction, tau by the same march (cone_half_angle
// 0: a thin ray, the per-direction transmittance of the brute-force reference).
float transmittance_along(const DensityVolume& volume, glm::vec3 world_point, glm::vec3 direction,
                          float cone_half_angle, float extinction, int max_steps = kShadowMaxSteps);

// The march's optical depth (no cut-off), for tests and studies.
float optical_depth_along(const DensityVolume& volume, glm::vec3 world_point, glm::vec3 direction,
                          float cone_half_angle, int max_steps = kShadowMaxSteps);

// The cone half-angle of a lobe of bandwidth lambda: the angle where G = e^{-1/2}, ~ lambda / sqrt(2)
// (glsl/hs_transmittance.glsl derives it), at most 60 degrees.
float srbf_cone_half_angle(float lambda);

// Bytes held by the grid's values.
size_t transmittance_bytes(const TransmittanceGrid& grid);

} // namespace hairshade
