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
// counted as if across the ray). T is the light that reaches a fibre unscattered, the fibres on the way
// opaque: the forward-scattered rest is the dual-scattering term's (hs_dual_scattering.glsl, whose n =
// sigma tau at this default). Calibrated against the path tracer's ray-traced shadows (pathtrace
// --max-depth 1, real fibres; the blond default scene, energy conserving, 96x72, studio, forest and
// courtyard maps): the reference's total over depth 1's is 1.12, 1.09, 1.18 at 0.72 (the fibres that rays
// across a head really cross per density count, hairshade_transmittance_bench --truth), 1.02, 0.99, 1.05
// at 0.9 (the same without the head) and 0.98, 0.95, 0.99 at 1.0; the shading points see denser fibres
// than such rays do. PathTraceCli.TheDensityShadowsAtTheDefaultExtinctionMatchTheRayTracedOnes pins it.
// 0.6 before (0.72 x the 0.82 of the light a crossed brown fibre takes out of the beam: its TT light let
// through, which the dual term now adds): the reference 18-30% brighter than the ray-traced shadows.
constexpr float kDefaultShadowExtinction = 0.9f;

// Steps of one march (glsl/hs_transmittance.glsl's HS_SHADOW_MAX_STEPS, for llvmpipe's loop limit).
constexpr int kShadowMaxSteps = 64;

// The marches of a wide light's effective transmittance (TransmittanceOptions::lobe_samples): the mean of
// exp(-sigma tau) over its lobe, not exp(-sigma x the lobe's mean tau), which Jensen's inequality puts below
// it by how much the depth varies across the lobe (most for wide lights, the sky of an outdoor map, and for
// strands that hang below the head). Three cones of half-angle kLobeSampleCone x the light's, 120 degrees apart
// at sqrt(2) x its cone half-angle s from xi (the lobe as a 2D Gaussian of per-axis spread s: the points'
// second moment is the lobe's). Measured against the path tracer's single scattering (the default scene,
// 96x72, energy conserving; xu against pathtrace depth 1, relative L1 over 8x8 blocks; lobe_transmittance's
// comment in docs/rendering.md has every map): forest, brown, 16 lights 0.236 with one cone, 0.111 with three;
// 64 lights 0.101, 0.050. Seven cones (a centre and a ring of six, half-angle s/2) measured alike (0.112,
// 0.053) at twice the cost; three of half-angle 0.7 s were worse (0.173, 0.071). The grid costs 4.6x the one
// cone's (16 lights, default hair: 1.63 s against 0.36 s on 2 cores).
// lobe_samples n >= 2 puts n such cones on the ring, equally spaced (2: two, the lobe's spread along one axis
// only; 3 the measured default).
constexpr int kLobeSamples = 3;
constexpr int kMaxLobeSamples = 6;
constexpr float kLobeSampleCone = 0.4f;
// Lights whose cone half-angle is below this take one march whatever lobe_samples says (the depth varies
// little across a narrow lobe, and the march costs three times as much).
constexpr float kLobeSplitHalfAngle = 0.1f;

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
    // Marches a wide light's lobe is averaged over (lobe_transmittance): 1 = one cone march, exp of the
    // lobe's mean depth; n = 2 .. 6 the mean of exp over n narrower cones (kLobeSamples).
    int lobe_samples = kLobeSamples;
};

// For every grid voxel occupied by hair or next to an occupied one, and each light j:
// T~ = exp(-sigma tau~), tau~ the optical depth towards xi_j averaged over the light's lobe by the cone
// march of glsl/hs_transmittance.glsl (half-angle srbf_cone_half_angle(lambda_j)), or for wide lights the
// mean of exp over three narrower cones (options.lobe_samples, lobe_transmittance); other voxels 1.
// Threads share the voxels; each value depends only on its voxel and light, so the result is the same
// for any thread count. `progress` (stage "transmittance"), on the calling thread, ends with 1. Throws
// InputError for bad options or lights.
TransmittanceGrid effective_transmittance(const DensityVolume& volume, const std::vector<SrbfLight>& lights,
                                          const TransmittanceOptions& options = {}, const ProgressFn& progress = {});

// exp(-extinction tau) from world_point along the unit direction, tau by the same march (cone_half_angle
// 0: a thin ray, the per-direction transmittance of the brute-force reference).
float transmittance_along(const DensityVolume& volume, glm::vec3 world_point, glm::vec3 direction,
                          float cone_half_angle, float extinction, int max_steps = kShadowMaxSteps);

// The effective transmittance of one light (xi unit, bandwidth lambda) at a point: with samples 1, or a cone
// half-angle below kLobeSplitHalfAngle, exp(-extinction tau~) of the cone march (half-angle
// srbf_cone_half_angle); with n = 2 .. 6, the mean of exp(-extinction tau) over n cones on kLobeSamples' ring.
float lobe_transmittance(const DensityVolume& volume, glm::vec3 world_point, glm::vec3 xi, float lambda,
                         float extinction, int samples = kLobeSamples, int max_steps = kShadowMaxSteps);

// The march's optical depth (no cut-off), for tests and studies.
float optical_depth_along(const DensityVolume& volume, glm::vec3 world_point, glm::vec3 direction,
                          float cone_half_angle, int max_steps = kShadowMaxSteps);

// The cone half-angle of a lobe of bandwidth lambda: the angle where G = e^{-1/2}, ~ lambda / sqrt(2)
// (glsl/hs_transmittance.glsl derives it), at most 60 degrees.
float srbf_cone_half_angle(float lambda);

// Bytes held by the grid's values.
size_t transmittance_bytes(const TransmittanceGrid& grid);

} // namespace hairshade
