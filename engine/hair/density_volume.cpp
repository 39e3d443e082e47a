// Splatting strands into the density volume, its mip pyramid, and the GL-like sampler of it.
#include "hair/density_volume.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "hair/head.h"
#include "input_error.h"

namespace hairshade {

namespace {

constexpr int kMinResolution = 32;
constexpr int kMaxResolution = 128;
constexpr float kAutoVoxelFibreWidths = 1.0f; // see auto_density_resolution

// Levels of the pyramid for a longest side of n voxels: the coarsest keeps at least 4 voxels there.
int level_count_for(int n) {
    int levels = 1;
    while ((n >> levels) >= 4 && levels < 8) ++levels;
    return levels;
}

int round_up(int n, int multiple) { return (n + multiple - 1) / multiple * multiple; }

size_t cells(glm::ivec3 d) { return size_t(d.x) * size_t(d.y) * size_t(d.z); }

// Adds `mass` at voxel coordinate c (texel-centred: voxel i's centre is at i) with trilinear weights.
void splat(std::vector<float>& grid, glm::ivec3 d, glm::vec3 c, float mass) {
    glm::vec3 f0 = glm::floor(c);
    glm::ivec3 i0(f0);
    glm::vec3 w1 = c - f0, w0 = glm::vec3(1.0f) - w1;
    // The padding keeps i0 in [0, d - 2]; clamp anyway so a rounding at the box edge cannot write outside.
    i0 = glm::clamp(i0, glm::ivec3(0), d - glm::ivec3(2));
    size_t sx = 1, sy = size_t(d.x), sz = size_t(d.x) * size_t(d.y);
    float* p = grid.data() + size_t(i0.x) + sy * size_t(i0.y) + sz * size_t(i0.z);
    float m00 = mass * w0.z * w0.y, m01 = mass * w0.z * w1.y, m10 = mass * w1.z * w0.y, m11 = mass * w1.z * w1.y;
    p[0] += m00 * w0.x;
    p[sx] += m00 * w1.x;
    p[sy] += m01 * w0.x;
    p[sy + sx] += m01 * w1.x;
    p[sz] += m10 * w0.x;
    p[sz + sx] += m10 * w1.x;
    p[sz + sy] += m11 * w0.x;
    p[sz + sy + sx] += m11 * w1.x;
}

// Level l + 1 from level l: the mean of each 2 x 2 x 2 block (the dims are even by construction).
std::vector<float> halve(const std::vector<float>& fine, glm::ivec3 fd) {
    glm::ivec3 cd = fd / 2;
    std::vector<float> coarse(cells(cd));
    size_t sy = size_t(fd.x), sz = size_t(fd.x) * size_t(fd.y);
    for (int z = 0; z < cd.z; ++z)
        for (int y = 0; y < cd.y; ++y)
            for (int x = 0; x < cd.x; ++x) {
                const float* p = fine.data() + size_t(2 * x) + sy * size_t(2 * y) + sz * size_t(2 * z);
                float s = (p[0] + p[1]) + (p[sy] + p[sy + 1]) + (p[sz] + p[sz + 1]) + (p[sz + sy] + p[sz + sy + 1]);
                coarse[size_t(x) + size_t(cd.x) * (size_t(y) + size_t(cd.y) * size_t(z))] = 0.125f * s;
            }
    return coarse;
}

thread_local DensityBinding* g_binding = nullptr;

} // namespace

// The rule: a voxel of one fibre width, 32 .. 128 voxels along the longest side. Measured with
// hairshade_transmittance_bench --truth (tests/bench/transmittance_bench.cpp), which casts rays against the
// true fibres: the cone march's tau~ against the lobe's mean count of fibres crossed weighted 1/sin(angle)
// (what a density of fibres "as if across the ray" estimates), 120 hair points x 4 directions, lambda 0.25,
// mean |error| in crossings at N = 32, 64, 128, 192, 256:
//   head, 10,000 strands, fibre 0.04 (the default scene): 2.07, 1.18, 0.89, 0.81, 0.77 (of 9.7)
//   head, 3,000 strands, fibre 0.2:                       3.67, 2.29, 1.59, 1.48, 1.47 (of 16.0)
//   head, 1,000 strands, fibre 0.04:                      0.28, 0.21, 0.17, 0.18, 0.19 (of 1.0)
// The error reaches its floor at 128 .. 192 voxels for fibres 5x apart in width and strands 10x apart in
// number: what the volume has to resolve is the hair's layering, not its fibres. 192 would cost 3.4x the
// memory of 128 (whose level 0 is at most 8 MiB) for 7% to 9% less error on the two dense heads, 256 8x
// for 7% to 13%. Voxels under a fibre width would resolve single fibres, which a density cannot describe:
// that bound only acts on hair under ~124 fibres across (swatches), the floor of 32 on toy inputs.
int auto_density_resolution(const StrandSet& hair) {
    Bounds b = bounds_of(hair);
    float longest = std::max({b.max.x - b.min.x, b.max.y - b.min.y, b.max.z - b.min.z});
    double width = 0.0;
    for (float r : hair.radius) width += 2.0 * double(r);
    width = hair.radius.empty() ? 0.0 : width / double(hair.radius.size());
    if (!(width > 0.0)) return kMinResolution;
    double n = std::ceil(double(longest) / (double(kAutoVoxelFibreWidths) * width)) + 2.0 * DensityOptions{}.padding;
    return int(std::clamp(n, double(kMinResolution), double(kMaxResolution)));
}

DensityVolume build_density_volume(const StrandSet& hair, const DensityOptions& options) {
    if (hair.points.empty() || hair.strand_count() == 0) throw InputError("density volume: the hair has no strands");
    if (hair.radius.size() != hair.points.size())
        throw InputError("density volume: radius count differs from the point count");
    if (options.padding < 1) throw InputError("density volume: padding must be at least 1 voxel");
    const bool with_head = options.head && !options.head->empty();
    Bounds b = bounds_of(hair);
    int n = options.resolution > 0 ? options.resolution : auto_density_resolution(hair);
    if (with_head) { // the box holds the head too; the automatic resolution keeps the hair's voxel (up to 128)
        Bounds h = bounds_of(*options.head);
        glm::vec3 hair_size = b.max - b.min;
        b.min = glm::min(b.min, h.min), b.max = glm::max(b.max, h.max);
        glm::vec3 size = b.max - b.min;
        float grow = std::max({size.x, size.y, size.z}) / std::max({hair_size.x, hair_size.y, hair_size.z, 1e-6f});
        if (options.resolution <= 0 && grow > 1.0f)
            n = std::min(kMaxResolution, std::max(n, int(std::ceil(float(n) * grow))));
    }
    if (n < 2 * options.padding + 1 || n > 1024)
        throw InputError("density volume: resolution must be " + std::to_string(2 * options.padding + 1) +
                         " .. 1024 (got " + std::to_string(n) + ")");

    int levels = level_count_for(n);
    int multiple = 1 << (levels - 1);
    n = round_up(n, multiple);

    glm::vec3 size = b.max - b.min;
    float longest = std::max({size.x, size.y, size.z, 1e-6f});
    DensityVolume v;
    v.voxel = longest / float(n - 2 * options.padding);
    for (int a = 0; a < 3; ++a) {
        int inner = std::max(1, int(std::ceil(size[a] / v.voxel)));
        v.dims[a] = round_up(std::min(inner, n - 2 * options.padding) + 2 * options.padding, multiple);
    }
    v.origin = b.center() - 0.5f * glm::vec3(v.dims) * v.voxel;

    // level 0: splat masses (length x 2 radius), then divide by the voxel volume
    std::vector<float> mass(cells(v.dims), 0.0f);
    const float half_voxel = 0.5f * v.voxel;
    for (size_t s = 0; s < hair.strand_count(); ++s) {
        for (uint32_t i = hair.strand_start[s]; i + 1 < hair.strand_start[s + 1]; ++i) {
            glm::vec3 a = hair.points[i], e = hair.points[i + 1];
            float len = glm::length(e - a);
            if (!(len > 0.0f)) continue;
            int steps = std::max(1, int(std::ceil(len / half_voxel)));
            float piece = len / float(steps);
            for (int k = 0; k < steps; ++k) {
                float t = (float(k) + 0.5f) / float(steps);
                float r = hair.radius[i] + t * (hair.radius[i + 1] - hair.radius[i]);
                // midpoint rule: exact for the linearly varying radius
                glm::vec3 c = (a + t * (e - a) - v.origin) / v.voxel - glm::vec3(0.5f);
                splat(mass, v.dims, c, piece * 2.0f * r);
            }
        }
    }
    const float inv_volume = 1.0f / (v.voxel * v.voxel * v.voxel);
    for (float& m : mass) m *= inv_volume;
    if (with_head) { // opaque, its mass kept apart so that the hair's stays checkable
        std::vector<float> inside = head_inside_fraction(*options.head, v.dims, v.origin, v.voxel);
        const float head_density = kHeadCrossingsPerVoxel / v.voxel;
        double head_sum = 0.0;
        for (size_t i = 0; i < mass.size(); ++i) {
            mass[i] += head_density * inside[i];
            head_sum += double(head_density) * double(inside[i]);
        }
        v.head_mass = head_sum * double(v.voxel) * double(v.voxel) * double(v.voxel);
        v.has_head = true;
    }
    v.levels.push_back(std::move(mass));
    for (int l = 1; l < levels; ++l) v.levels.push_back(halve(v.levels.back(), v.level_dims(l - 1)));
    return v;
}

namespace {

// Texel-centred trilinear lookup of one level with GL_CLAMP_TO_BORDER (border 0); the hot path of the march.
inline float trilinear(const DensityVolume& v, int level, glm::vec3 uvw) {
    const int dx = v.dims.x >> level, dy = v.dims.y >> level, dz = v.dims.z >> level;
    const float cx = uvw.x * float(dx) - 0.5f, cy = uvw.y * float(dy) - 0.5f, cz = uvw.z * float(dz) - 0.5f;
    // all eight texels in the border (or NaN): 0
    if (!(cx > -1.0f && cy > -1.0f && cz > -1.0f && cx < float(dx) && cy < float(dy) && cz < float(dz))) return 0.0f;
    const int x0 = int(cx + 1.0f) - 1, y0 = int(cy + 1.0f) - 1, z0 = int(cz + 1.0f) - 1; // floor, as c > -1
    const float wx = cx - float(x0), wy = cy - float(y0), wz = cz - float(z0);
    const float* data = v.levels[size_t(level)].data();
    const size_t sy = size_t(dx), sz = size_t(dx) * size_t(dy);
    float c0, c1, c2, c3, c4, c5, c6, c7;
    if (x0 >= 0 && y0 >= 0 && z0 >= 0 && x0 + 1 < dx && y0 + 1 < dy && z0 + 1 < dz) {
        const float* p = data + size_t(x0) + sy * size_t(y0) + sz * size_t(z0);
        c0 = p[0], c1 = p[1], c2 = p[sy], c3 = p[sy + 1];
        c4 = p[sz], c5 = p[sz + 1], c6 = p[sz + sy], c7 = p[sz + sy + 1];
    } else {
        float c[8];
        for (int k = 0; k < 8; ++k) {
            int x = x0 + (k & 1), y = y0 + ((k >> 1) & 1), z = z0 + (k >> 2);
            bool inside = x >= 0 && y >= 0 && z >= 0 && x < dx && y < dy && z < dz;
            c[k] = inside ? data[size_t(x) + sy * size_t(y) + sz * size_t(z)] : 0.0f;
        }
        c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3], c4 = c[4], c5 = c[5], c6 = c[6], c7 = c[7];
    }
    const float x00 = c0 + wx * (c1 - c0), x10 = c2 + wx * (c3 - c2);
    const float x01 = c4 + wx * (c5 - c4), x11 = c6 + wx * (c7 - c6);
    const float y0v = x00 + wy * (x10 - x00), y1v = x01 + wy * (x11 - x01);
    return y0v + wz * (y1v - y0v);
}

} // namespace

float sample_density_level(const DensityVolume& v, int level, glm::vec3 uvw) { return trilinear(v, level, uvw); }

float sample_density(const DensityVolume& v, glm::vec3 uvw, float level) {
    int top = v.level_count() - 1;
    if (top < 0) return 0.0f;
    float lod = std::clamp(level, 0.0f, float(top));
    int l0 = int(lod);
    float f = lod - float(l0);
    float a = trilinear(v, l0, uvw);
    if (f <= 0.0f || l0 >= top) return a;
    return a + f * (trilinear(v, l0 + 1, uvw) - a);
}

size_t density_bytes(const DensityVolume& v) {
    size_t n = 0;
    for (const auto& l : v.levels) n += l.size() * sizeof(float);
    return n;
}

DensityBinding::DensityBinding(const DensityVolume& volume) : volume_(volume), previous_(g_binding) {
    g_binding = this;
}
DensityBinding::~DensityBinding() { g_binding = previous_; }

namespace sl {

// The C++ side of glsl/hs_transmittance.glsl's density lookup: the volume bound on this thread.
float hs_density_lod(glm::vec3 uvw, float level) {
    if (!g_binding) return 0.0f;
    g_binding->count_lookup();
    return sample_density(g_binding->volume(), uvw, level);
}

} // namespace sl

} // namespace hairshade
