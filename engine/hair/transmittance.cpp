// Effective transmittance on a grid over the hair: the GLSL cone march (C++ mirror) for every voxel and light, on all cores.
#include "hair/transmittance.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <thread>

#include <glm/geometric.hpp>

#include "constants.h"
#include "hair/shadow_mirror.h"
#include "input_error.h"

namespace hairshade {

static_assert(kShadowMaxSteps == sl::HS_SHADOW_MAX_STEPS, "transmittance.h and hs_transmittance.glsl disagree");

namespace {

sl::HsDensityGrid march_grid(const DensityVolume& v) {
    sl::HsDensityGrid g;
    g.origin = v.origin;
    g.dims = glm::vec3(v.dims);
    g.voxel = v.voxel;
    g.max_level = float(std::max(0, v.level_count() - 1));
    return g;
}

void check_lobe_samples(int samples) {
    if (samples < 1 || samples > kMaxLobeSamples)
        throw InputError("transmittance: lobe_samples must be 1 .. " + std::to_string(kMaxLobeSamples));
}

void check_volume(const DensityVolume& v) {
    if (v.levels.empty() || v.dims.x < 1 || v.dims.y < 1 || v.dims.z < 1 || !(v.voxel > 0.0f))
        throw InputError("transmittance: the density volume is empty");
}

// Grid voxels holding any density (a block of f^3 level-0 voxels each), then dilated by one voxel in
// all 26 directions: the voxels a trilinear lookup at an occupied voxel reads.
std::vector<uint32_t> voxels_to_march(const DensityVolume& v, glm::ivec3 gd, int f) {
    std::vector<uint8_t> occupied(size_t(gd.x) * gd.y * gd.z, 0);
    const std::vector<float>& d = v.levels[0];
    for (int z = 0; z < v.dims.z; ++z)
        for (int y = 0; y < v.dims.y; ++y)
            for (int x = 0; x < v.dims.x; ++x)
                if (d[size_t(x) + size_t(v.dims.x) * (size_t(y) + size_t(v.dims.y) * size_t(z))] > 0.0f)
                    occupied[size_t(x / f) + size_t(gd.x) * (size_t(y / f) + size_t(gd.y) * size_t(z / f))] = 1;
    std::vector<uint32_t> out;
    for (int z = 0; z < gd.z; ++z)
        for (int y = 0; y < gd.y; ++y)
            for (int x = 0; x < gd.x; ++x) {
                bool near = false;
                for (int dz = -1; dz <= 1 && !near; ++dz)
                    for (int dy = -1; dy <= 1 && !near; ++dy)
                        for (int dx = -1; dx <= 1 && !near; ++dx) {
                            int a = x + dx, b = y + dy, c = z + dz;
                            near = a >= 0 && b >= 0 && c >= 0 && a < gd.x && b < gd.y && c < gd.z &&
                                   occupied[size_t(a) + size_t(gd.x) * (size_t(b) + size_t(gd.y) * size_t(c))];
                        }
                if (near) out.push_back(uint32_t(x + gd.x * (y + gd.y * z)));
            }
    return out;
}

// lobe_transmittance on a bound grid: one cone march, or the mean of exp over `samples` narrower cones.
float lobe_transmittance_on(const sl::HsDensityGrid& grid, glm::vec3 x, glm::vec3 xi, float cone, float extinction,
                            int samples, int max_steps) {
    if (samples <= 1 || cone < kLobeSplitHalfAngle)
        return sl::hs_transmittance(grid, x, xi, cone, extinction, max_steps);
    glm::vec3 helper = std::abs(xi.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    glm::vec3 t = glm::normalize(glm::cross(xi, helper)), b = glm::cross(xi, t);
    const float ring = std::sqrt(2.0f) * cone, sub = kLobeSampleCone * cone;
    float sum = 0.0f;
    for (int k = 0; k < samples; ++k) {
        float a = float(kTwoPi) * float(k) / float(samples); // equally spaced on the ring
        glm::vec3 d = std::cos(ring) * xi + std::sin(ring) * (std::cos(a) * t + std::sin(a) * b);
        sum += sl::hs_transmittance(grid, x, glm::normalize(d), sub, extinction, max_steps) / float(samples);
    }
    return sum;
}

} // namespace

float lobe_transmittance(const DensityVolume& v, glm::vec3 x, glm::vec3 xi, float lambda, float extinction, int samples,
                         int max_steps) {
    check_volume(v);
    if (!(extinction >= 0.0f) || !std::isfinite(extinction))
        throw InputError("shadow.extinction must be a number >= 0");
    check_lobe_samples(samples);
    DensityBinding bind(v);
    return lobe_transmittance_on(march_grid(v), x, glm::normalize(xi), sl::hs_srbf_cone_half_angle(lambda), extinction,
                                 samples, max_steps);
}

float srbf_cone_half_angle(float lambda) { return sl::hs_srbf_cone_half_angle(lambda); }

float optical_depth_along(const DensityVolume& v, glm::vec3 x, glm::vec3 direction, float cone_half_angle,
                          int max_steps) {
    check_volume(v);
    DensityBinding bind(v);
    return sl::hs_optical_depth(march_grid(v), x, glm::normalize(direction), cone_half_angle, max_steps, 3.0e38f);
}

float transmittance_along(const DensityVolume& v, glm::vec3 x, glm::vec3 direction, float cone_half_angle,
                          float extinction, int max_steps) {
    check_volume(v);
    if (!(extinction >= 0.0f) || !std::isfinite(extinction))
        throw InputError("shadow.extinction must be a number >= 0");
    DensityBinding bind(v);
    return sl::hs_transmittance(march_grid(v), x, glm::normalize(direction), cone_half_angle, extinction, max_steps);
}

TransmittanceGrid effective_transmittance(const DensityVolume& v, const std::vector<SrbfLight>& lights,
                                          const TransmittanceOptions& options, const ProgressFn& progress) {
    check_volume(v);
    if (!(options.extinction >= 0.0f) || !std::isfinite(options.extinction))
        throw InputError("shadow.extinction must be a number >= 0");
    if (options.max_grid < 1 || options.max_grid > 64) throw InputError("transmittance: max_grid must be 1 .. 64");
    check_lobe_samples(options.lobe_samples);
    if (options.max_steps < 1 || options.max_steps > sl::HS_SHADOW_STEP_LIMIT)
        throw InputError("transmittance: max_steps must be 1 .. " + std::to_string(sl::HS_SHADOW_STEP_LIMIT));
    std::vector<glm::vec3> xi(lights.size());
    std::vector<float> cone(lights.size());
    for (size_t j = 0; j < lights.size(); ++j) {
        float len = glm::length(lights[j].xi);
        if (!(len > 0.0f) || !std::isfinite(len) || !(lights[j].lambda > 0.0f))
            throw InputError("transmittance: light " + std::to_string(j) + " has no direction or a bandwidth <= 0");
        xi[j] = lights[j].xi / len;
        cone[j] = sl::hs_srbf_cone_half_angle(lights[j].lambda);
    }

    // the lattice of pyramid level g (or of its blocks, past the pyramid): the coarsest <= max_grid a side
    int g = 0;
    while (std::max({v.dims.x, v.dims.y, v.dims.z}) > (options.max_grid << g)) ++g;
    int f = 1 << g;
    TransmittanceGrid out;
    out.dims = (v.dims + glm::ivec3(f - 1)) / f;
    out.origin = v.origin;
    out.voxel = v.voxel * float(f);
    out.lights = int(lights.size());
    out.density_level = g;
    out.values.assign(size_t(out.dims.x) * out.dims.y * out.dims.z * lights.size(), 1.0f);
    std::vector<uint32_t> todo = voxels_to_march(v, out.dims, f);
    out.marched_voxels = todo.size();
    if (lights.empty() || todo.empty()) {
        if (progress) progress("transmittance", 1.0);
        return out;
    }

    // Work in bricks of 4 x 4 x 4 grid voxels, light by light: neighbouring parallel marches read the same
    // texels, which keeps the pyramid's cache lines warm (the march is bound by its lookups).
    constexpr uint32_t kBrick = 4;
    auto brick_of = [&](uint32_t i) {
        uint32_t x = i % uint32_t(out.dims.x), y = i / uint32_t(out.dims.x) % uint32_t(out.dims.y),
                 z = i / (uint32_t(out.dims.x) * uint32_t(out.dims.y));
        uint32_t bx = (uint32_t(out.dims.x) + kBrick - 1) / kBrick, by = (uint32_t(out.dims.y) + kBrick - 1) / kBrick;
        return x / kBrick + bx * (y / kBrick + by * (z / kBrick));
    };
    std::stable_sort(todo.begin(), todo.end(), [&](uint32_t a, uint32_t b) { return brick_of(a) < brick_of(b); });
    std::vector<size_t> starts = {0};
    for (size_t k = 1; k < todo.size(); ++k)
        if (brick_of(todo[k]) != brick_of(todo[k - 1])) starts.push_back(k);
    starts.push_back(todo.size());
    const size_t chunks = starts.size() - 1;

    const sl::HsDensityGrid grid = march_grid(v);
    std::atomic<size_t> next{0}, done{0};
    auto work = [&](bool report) {
        DensityBinding bind(v);
        for (size_t c; (c = next.fetch_add(1)) < chunks;) {
            for (size_t j = 0; j < lights.size(); ++j)
                for (size_t k = starts[c]; k < starts[c + 1]; ++k) {
                    uint32_t i = todo[k];
                    int x = int(i % uint32_t(out.dims.x)), y = int(i / uint32_t(out.dims.x) % uint32_t(out.dims.y)),
                        z = int(i / (uint32_t(out.dims.x) * uint32_t(out.dims.y)));
                    glm::vec3 centre = out.origin + (glm::vec3(x, y, z) + glm::vec3(0.5f)) * out.voxel;
                    out.values[size_t(i) * lights.size() + j] = lobe_transmittance_on(
                        grid, centre, xi[j], cone[j], options.extinction, options.lobe_samples, options.max_steps);
                }
            size_t finished = done.fetch_add(1) + 1;
            if (report && progress) progress("transmittance", double(finished) / double(chunks));
        }
    };
    unsigned threads =
        options.threads > 0 ? unsigned(options.threads) : std::max(1u, std::thread::hardware_concurrency());
    threads = unsigned(std::min<size_t>(threads, chunks));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, false);
    work(true);
    for (auto& t : pool) t.join();
    if (progress) progress("transmittance", 1.0);
    return out;
}

size_t transmittance_bytes(const TransmittanceGrid& grid) { return grid.values.size() * sizeof(float); }

} // namespace hairshade
