// The ground-truth renderer: a CPU path tracer over the real fibres (Embree round curves) with the exact
// Marschner model, the environment map as the light (luminance sampling + BSDF sampling, MIS), on the
// raster's camera and pixel grid; every core, deterministic for a seed.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "hair/head_mesh.h"
#include "hair/strands.h"
#include "image/image.h"
#include "pathtrace/env_light.h"
#include "progress.h"
#include "scattering/fiber_params.h"

namespace hairshade {

// Where a pixel's samples go. Box: uniform over the pixel (the box filter the raster's 4x MSAA
// approximates); Msaa4: only the four points of the standard 4x pattern, so edges are covered exactly as
// the raster covers them (its sample points in window coordinates, y up from the pixel's bottom left).
enum class PixelFilter { Box, Msaa4 };
const char* pixel_filter_name(PixelFilter f);            // "box" | "msaa4"
PixelFilter parse_pixel_filter(const std::string& name); // InputError otherwise
inline constexpr float kMsaa4Positions[4][2] = {{0.375f, 0.125f}, {0.875f, 0.375f}, {0.125f, 0.625f}, {0.625f, 0.875f}};

struct PathTraceSettings {
    int width = 64, height = 64;
    int spp = 16;      // samples a pixel, 1 .. 1,000,000 (two halves: even and odd samples)
    int max_depth = 8; // scattering events a path, 1 = single scattering
    uint64_t seed = 1;
    int threads = 0;        // 0: every core
    bool occlusion = true;  // false: no ray but the camera's is traced (every scattered direction sees the map)
    int roulette_depth = 3; // Russian roulette from this many scatterings on
    PixelFilter filter = PixelFilter::Box;
    bool background = true;     // camera rays that miss see the map (else black)
    glm::vec3 lobe_gains{1.0f}; // R, TT, TRT
};

// Throws InputError naming the first setting out of range.
void validate(const PathTraceSettings& s);

// The view: NDC corners unprojected (the raster's projection * view, inverted).
struct PathTraceCamera {
    glm::mat4 inverse_view_projection{1.0f};
};

struct PathTraceResult {
    Image image;                      // linear RGB, row 0 at the top: the mean of every sample
    Image half_a, half_b;             // the means of the even and of the odd samples
    std::vector<float> hair_coverage; // per pixel: the fraction of camera samples that hit a fibre
    uint64_t rays = 0;                // every ray traced: camera, continuation, occlusion
    double seconds = 0.0;             // wall time of the tracing (not the scene build)
    double build_seconds = 0.0;
    int threads = 0;
    // sum |A - B| / sum |image| over the hair (pixels with coverage > 0), all channels; the full image's
    // expected relative L1 error is half of it (A and B have twice its variance each, A - B four times).
    double half_difference = 0.0;
    // the same over kErrorBlock x kErrorBlock pixel blocks: each block's sums of A, B and the image over its
    // hair pixels compared (the error of block means, which comparisons over blocks see; edge blocks partial)
    double block_half_difference = 0.0;
    double error_estimate() const { return 0.5 * half_difference; }
    double block_error_estimate() const { return 0.5 * block_half_difference; }
    double rays_per_second() const { return seconds > 0.0 ? double(rays) / seconds : 0.0; }
};

// sum |a - b| / sum |reference| over pixels with mask > 0 and all channels (0 when the sum is 0).
double relative_l1_over(const Image& a, const Image& b, const Image& reference, const std::vector<float>& mask);

// The block size of PathTraceResult::block_half_difference.
inline constexpr int kErrorBlock = 8;

// The same over block x block pixel blocks (the last row and column of blocks partial): per block and channel
// the sums of a, b and reference over the pixels with mask > 0, then sum |sum a - sum b| / sum |sum reference|.
// block = 1 is relative_l1_over.
double relative_l1_over_blocks(const Image& a, const Image& b, const Image& reference, const std::vector<float>& mask,
                               int block);

PathTraceResult path_trace(const StrandSet& hair, const HeadMesh& head, const FiberParams& params,
                           const EnvironmentLight& light, const PathTraceCamera& camera,
                           const PathTraceSettings& settings, float radius_scale = 1.0f,
                           const ProgressFn& progress = {});

} // namespace hairshade
