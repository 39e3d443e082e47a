// The density volume (mass, mip pyramid, GL-like sampler) and the effective transmittance (slab, narrow lights, empty sides, threads).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "hair/density_volume.h"
#include "hair/procedural.h"
#include "hair/shadow_mirror.h"
#include "hair/transmittance.h"
#include "input_error.h"
#include "srbf/srbf_lights.h"

namespace hairshade {
namespace {

// sum over segments of length x (r0 + r1): the projected area the volume must hold
double hair_mass(const StrandSet& s) {
    double m = 0.0;
    for (size_t k = 0; k < s.strand_count(); ++k)
        for (uint32_t i = s.strand_start[k]; i + 1 < s.strand_start[k + 1]; ++i)
            m += double(glm::length(s.points[i + 1] - s.points[i])) * (double(s.radius[i]) + double(s.radius[i + 1]));
    return m;
}

double level_mass(const DensityVolume& v, int level) {
    double sum = 0.0;
    for (float d : v.levels[size_t(level)]) sum += d;
    double cell = double(v.voxel) * double(1 << level);
    return sum * cell * cell * cell;
}

StrandSet small_head(int strands = 800) {
    ProceduralHair h;
    h.strands = strands;
    h.radius = 0.02f;
    h.wave = 0.6f;
    return generate_hair(h);
}

// Strands along x (x in [-5, 5]) on a lattice of spacing s in y (y in [-5, 5]) and z: `layers` layers
// centred on z = 0, thickness layers x s. A ray along z far from the edges crosses layers x 2r / s
// fibres on average: the analytic optical depth.
struct Slab {
    StrandSet hair;
    float tau = 0.0f; // analytic optical depth across the slab along z
    float half_thick = 0.0f;
};

Slab make_slab(float s, int layers, float r, float extra_z = 0.0f) {
    Slab slab;
    StrandSet& h = slab.hair;
    h.strand_start.push_back(0);
    int ny = int(std::lround(10.0f / s));
    auto add = [&](glm::vec3 a, glm::vec3 b) {
        for (int i = 0; i <= 20; ++i) {
            h.points.push_back(a + (b - a) * (float(i) / 20.0f));
            h.radius.push_back(r);
        }
        h.strand_start.push_back(uint32_t(h.points.size()));
    };
    slab.half_thick = 0.5f * float(layers) * s;
    for (int k = 0; k < layers; ++k)
        for (int j = 0; j < ny; ++j) {
            float y = -5.0f + (float(j) + 0.5f) * s, z = -slab.half_thick + (float(k) + 0.5f) * s;
            add(glm::vec3(-5.0f, y, z), glm::vec3(5.0f, y, z));
        }
    // an optional witness strand that stretches the box along -z (a longer march)
    if (extra_z > 0.0f) add(glm::vec3(-5.0f, -5.0f, -extra_z), glm::vec3(-4.0f, -5.0f, -extra_z));
    finalize_strands(h, "slab");
    slab.tau = float(layers) * 2.0f * r / s;
    return slab;
}

TEST(DensityVolume, ConservesTheHairsProjectedArea) {
    StrandSet hair = small_head();
    // a radius varying along each strand (tapered tips) to check the midpoint rule's exactness
    for (size_t k = 0; k < hair.strand_count(); ++k)
        for (uint32_t i = hair.strand_start[k]; i < hair.strand_start[k + 1]; ++i)
            hair.radius[i] = 0.02f * (1.0f - 0.7f * float(i - hair.strand_start[k]) /
                                                 float(hair.strand_start[k + 1] - hair.strand_start[k]));
    double expected = hair_mass(hair);
    for (int n : {0, 24, 64, 128}) {
        DensityOptions o;
        o.resolution = n;
        DensityVolume v = build_density_volume(hair, o);
        EXPECT_NEAR(level_mass(v, 0) / expected, 1.0, 1e-3) << "resolution " << n;
    }
}

TEST(DensityVolume, PyramidIsAGlMipChainAndConservesTheMean) {
    DensityVolume v = build_density_volume(small_head(), DensityOptions{64, 2});
    ASSERT_GE(v.level_count(), 2);
    EXPECT_EQ(std::max({v.dims.x, v.dims.y, v.dims.z}), 64);
    int top = v.level_count() - 1;
    for (int a = 0; a < 3; ++a) EXPECT_EQ(v.dims[a] % (1 << top), 0) << "axis " << a;
    double base = level_mass(v, 0);
    for (int l = 1; l <= top; ++l) {
        glm::ivec3 prev = v.level_dims(l - 1), d = v.level_dims(l);
        for (int a = 0; a < 3; ++a) {
            EXPECT_EQ(d[a], prev[a] / 2);       // GL's floor rule ...
            EXPECT_EQ(d[a], (prev[a] + 1) / 2); // ... and halving rounded up agree
        }
        ASSERT_EQ(v.levels[size_t(l)].size(), size_t(d.x) * d.y * d.z);
        EXPECT_NEAR(level_mass(v, l) / base, 1.0, 1e-5) << "level " << l; // the mean times the volume
    }
    // the padding: the outermost voxels of level 0 are empty
    for (int z = 0; z < v.dims.z; ++z)
        for (int y = 0; y < v.dims.y; ++y)
            for (int x : {0, v.dims.x - 1})
                EXPECT_EQ(v.levels[0][size_t(x) + size_t(v.dims.x) * (y + size_t(v.dims.y) * z)], 0.0f);
}

TEST(DensityVolume, SamplerFiltersLikeGlLinearMipmapLinearWithBorder) {
    DensityVolume v;
    v.dims = glm::ivec3(4, 2, 2);
    v.voxel = 1.0f;
    v.levels.push_back(std::vector<float>(16, 0.0f));
    for (int i = 0; i < 16; ++i) v.levels[0][size_t(i)] = float(i);
    v.levels.push_back({0.0f, 0.0f});
    v.levels[1][0] = 10.0f, v.levels[1][1] = 20.0f; // level 1: 2 x 1 x 1
    auto uvw0 = [&](float x, float y, float z) {
        return glm::vec3((x + 0.5f) / 4.0f, (y + 0.5f) / 2.0f, (z + 0.5f) / 2.0f);
    };
    EXPECT_FLOAT_EQ(sample_density(v, uvw0(1, 1, 0), 0.0f), 5.0f);       // a texel centre
    EXPECT_FLOAT_EQ(sample_density(v, uvw0(1.5f, 0, 0), 0.0f), 1.5f);    // half-way along x
    EXPECT_FLOAT_EQ(sample_density(v, uvw0(1, 0.5f, 0.5f), 0.0f), 7.0f); // (1 + 5 + 9 + 13) / 4
    EXPECT_FLOAT_EQ(sample_density(v, glm::vec3(0.0f, 0.25f, 0.25f), 0.0f),
                    0.0f); // the face: half border (0), half texel 0
    EXPECT_FLOAT_EQ(sample_density(v, glm::vec3(1.0f, 0.25f, 0.25f), 0.0f), 1.5f); // half texel 3, half border
    EXPECT_FLOAT_EQ(sample_density(v, glm::vec3(-0.5f, 0.5f, 0.5f), 0.0f), 0.0f);  // outside: the border
    // level 1 and between levels; levels clamp to [0, last]
    glm::vec3 c1(0.25f, 0.5f, 0.5f); // level 1's first texel centre
    EXPECT_FLOAT_EQ(sample_density(v, c1, 1.0f), 10.0f);
    EXPECT_FLOAT_EQ(sample_density(v, c1, 7.0f), 10.0f);
    float l0 = sample_density(v, c1, 0.0f);
    EXPECT_FLOAT_EQ(sample_density(v, c1, 0.25f), l0 + 0.25f * (10.0f - l0));
    EXPECT_FLOAT_EQ(sample_density(v, c1, -3.0f), l0);
}

// The slab's optical depth along z, from a point just behind it (inside the padding) and from one far
// behind it (a witness strand stretches the box, so the 64-step march takes growing steps).
// Thin ray, tolerance 2% of tau: the lattice's spacing is about a quarter voxel (not a divisor of it), so
// the trilinear splat and lookup leave a lateral ripple well under 1%, and the midpoint steps crossing the
// profile's kinks add under 1%. Cone (lambda 0.25, half-angle 10 degrees), 5%: its footprint grows along
// the ray, and a kernel whose width grows as k s weighs each depth by (1/k) ln((1 + k/2)/(1 - k/2)) ~
// 1 + k^2/12 (1% at k = 2 tan 10 degrees), to which the coarse levels' alignment with the slab's faces adds
// a few per cent (measured +3.4% just behind, -3.8% far behind). The lateral footprint stays far from the edges.
TEST(Transmittance, SlabAttenuatesByItsAnalyticOpticalDepth) {
    const float sigma = kDefaultShadowExtinction;
    for (float far : {0.0f, 4.0f}) {
        Slab slab = make_slab(0.04f, 25, 0.0012f, far);
        ASSERT_NEAR(slab.tau, 1.5f, 1e-6f);
        DensityOptions o;
        o.resolution = 64;
        DensityVolume v = build_density_volume(slab.hair, o);
        glm::vec3 behind(0.3f, 0.2f, far > 0.0f ? -0.5f * far : -slab.half_thick - 1.5f * v.voxel);
        glm::vec3 up(0.0f, 0.0f, 1.0f);
        for (int steps : {kShadowMaxSteps, 1024})
            for (float cone : {0.0f, srbf_cone_half_angle(0.25f)}) {
                float tau = optical_depth_along(v, behind, up, cone, steps);
                std::printf("far %.0f, %4d steps, cone %.3f: tau / analytic %.4f\n", far, steps, cone, tau / slab.tau);
                EXPECT_NEAR(tau / slab.tau, 1.0f, cone > 0.0f ? 0.05f : 0.02f) << "far " << far << " steps " << steps;
                EXPECT_NEAR(transmittance_along(v, behind, up, cone, sigma, steps), std::exp(-sigma * tau), 1e-6f);
            }
        // looking away from the slab: nothing in the way
        EXPECT_FLOAT_EQ(transmittance_along(v, behind, glm::vec3(0, 0, -1), 0.0f, sigma), 1.0f);
    }
}

// An isolated strand does not shadow itself fully: the march starts HS_SHADOW_OFFSET voxels away.
TEST(Transmittance, LoneStrandShadowsItselfOnlySlightly) {
    StrandSet h;
    h.strand_start = {0};
    for (int i = 0; i <= 10; ++i) h.points.push_back(glm::vec3(float(i) - 5.0f, 0.0f, 0.0f)), h.radius.push_back(0.02f);
    h.strand_start.push_back(uint32_t(h.points.size()));
    finalize_strands(h, "strand");
    DensityOptions o;
    o.resolution = 64; // voxel about 0.17: four fibre widths
    DensityVolume v = build_density_volume(h, o);
    // a fibre across the ray is crossed once in 2r/voxel of the lateral positions: its own splat, half skipped
    float tau = optical_depth_along(v, glm::vec3(0.1f, 0.0f, 0.0f), glm::vec3(0, 1, 0), 0.0f);
    EXPECT_GT(tau, 0.0f);
    EXPECT_LT(tau, 0.5f * 0.04f / v.voxel + 1e-3f) << "voxel " << v.voxel;
    EXPECT_GT(transmittance_along(v, glm::vec3(0.1f, 0.0f, 0.0f), glm::vec3(0, 1, 0), 0.0f, 1.0f), 0.9f);
}

// Grid voxels that effective_transmittance marches: those with density at the grid's pyramid level in
// their 3 x 3 x 3 neighbourhood.
std::vector<bool> marched_voxels(const DensityVolume& v, const TransmittanceGrid& g) {
    glm::ivec3 d = v.level_dims(g.density_level);
    EXPECT_EQ(d, g.dims);
    const std::vector<float>& level = v.levels[size_t(g.density_level)];
    std::vector<bool> out(size_t(d.x) * d.y * d.z, false);
    for (int z = 0; z < d.z; ++z)
        for (int y = 0; y < d.y; ++y)
            for (int x = 0; x < d.x; ++x)
                for (int k = 0; k < 27; ++k) {
                    int a = x + k % 3 - 1, b = y + k / 3 % 3 - 1, c = z + k / 9 - 1;
                    if (a >= 0 && b >= 0 && c >= 0 && a < d.x && b < d.y && c < d.z &&
                        level[size_t(a) + size_t(d.x) * (size_t(b) + size_t(d.y) * size_t(c))] > 0.0f)
                        out[size_t(x) + size_t(d.x) * (size_t(y) + size_t(d.y) * size_t(z))] = true;
                }
    return out;
}

// llvmpipe stops all loops of a shader invocation after 65,535 iterations: the march's loop runs at most
// max_steps times (a lookup each), plus at most one lookup after it, for thin rays and cones, short paths
// and long ones (a box 128 voxels a side, crossed corner to corner).
TEST(Transmittance, MarchKeepsToItsStepBudget) {
    DensityVolume v = build_density_volume(small_head(300), DensityOptions{128, 2});
    sl::HsDensityGrid g;
    g.origin = v.origin, g.dims = glm::vec3(v.dims), g.voxel = v.voxel, g.max_level = float(v.level_count() - 1);
    size_t worst = 0;
    for (int steps : {16, 64})
        for (float cone : {0.0f, 0.01f, 0.2f, 1.0f})
            for (glm::vec3 corner : {glm::vec3(0.0f), glm::vec3(0.5f), glm::vec3(0.9f, 0.1f, 0.5f)})
                for (glm::vec3 d : {glm::vec3(1, 1, 1), glm::vec3(0, 0, 1), glm::vec3(-1, 0.2f, 0.1f)}) {
                    DensityBinding bind(v);
                    glm::vec3 x = v.origin + (corner * 0.98f + 0.01f) * v.extent();
                    float tau = sl::hs_optical_depth(g, x, glm::normalize(d), cone, steps, 3e38f);
                    EXPECT_TRUE(std::isfinite(tau) && tau >= 0.0f);
                    EXPECT_LE(bind.lookups(), size_t(steps) + 1) << "steps " << steps << " cone " << cone;
                    if (steps == 64) worst = std::max(worst, bind.lookups());
                }
    std::printf("most lookups of a 64-step march: %zu\n", worst);
}

TEST(Transmittance, NarrowLightConvergesToTheThinRay) {
    StrandSet hair = small_head(1500);
    DensityOptions o;
    o.resolution = 48;
    DensityVolume v = build_density_volume(hair, o);
    glm::vec3 xi = glm::normalize(glm::vec3(0.55f, 0.55f, 0.65f));
    TransmittanceOptions to;
    to.threads = 2;
    double previous = 1e30;
    for (float lambda : {0.3f, 0.1f, 0.03f, 0.01f}) {
        TransmittanceGrid g = effective_transmittance(v, {SrbfLight{xi, lambda, glm::vec3(1.0f)}}, to);
        std::vector<bool> marched = marched_voxels(v, g);
        double worst = 0.0, mean = 0.0;
        size_t n = 0;
        for (int z = 0; z < g.dims.z; ++z)
            for (int y = 0; y < g.dims.y; ++y)
                for (int x = 0; x < g.dims.x; ++x) {
                    if (!marched[size_t(x) + size_t(g.dims.x) * (size_t(y) + size_t(g.dims.y) * size_t(z))]) continue;
                    glm::vec3 c = g.origin + (glm::vec3(x, y, z) + 0.5f) * g.voxel;
                    float thin = transmittance_along(v, c, xi, 0.0f, to.extinction);
                    double d = std::abs(double(g.at(x, y, z, 0)) - double(thin));
                    worst = std::max(worst, d), mean += d, ++n;
                }
        ASSERT_EQ(n, g.marched_voxels);
        mean /= double(n);
        std::printf("lambda %.2f: cone against thin ray over %zu voxels, mean %.2e, worst %.2e\n", lambda, n, mean,
                    worst);
        EXPECT_LT(mean, previous);
        previous = mean;
        if (lambda == 0.01f) {
            EXPECT_LT(mean, 1e-3);
            EXPECT_LT(worst, 0.02);
        }
    }
}

// Light from +z reaches the slab's top unshadowed: the first marched voxel above it with no density in
// it holds exactly 1; the top voxel with hair sees at most the part of the slab above its centre; from -z
// the voxel above sees the whole slab.
// A wide light's effective transmittance is the mean of exp(-sigma tau) over its lobe, not exp(-sigma x the
// lobe's mean tau) of one cone march: at hair points of a small head, the three cones of lobe_transmittance
// against the lobe's G-weighted mean of thin-ray transmittances (about 600 directions of a Fibonacci sphere)
// are nearer it than the one cone, in the mean and per point. Narrow lights take one march either way.
TEST(Transmittance, WideLightsAverageExpOverTheirLobe) {
    StrandSet hair = small_head(1500);
    DensityOptions o;
    o.resolution = 48;
    DensityVolume v = build_density_volume(hair, o);
    const float sigma = kDefaultShadowExtinction, lambda = 0.6f;
    const glm::vec3 xi = glm::normalize(glm::vec3(0.3f, 0.9f, 0.3f));
    const SrbfLight light{xi, lambda, glm::vec3(1.0f)};
    std::vector<glm::vec3> dirs;
    std::vector<double> weights;
    const int n_dirs = 1000;
    for (int k = 0; k < n_dirs; ++k) { // Fibonacci sphere: equal solid angles
        double z = 1.0 - (k + 0.5) * 2.0 / n_dirs, r = std::sqrt(1.0 - z * z), a = k * 2.39996323;
        glm::vec3 w(float(r * std::cos(a)), float(z), float(r * std::sin(a)));
        double g = srbf_radiance({light}, w).x;
        if (g > 1e-3) {
            dirs.push_back(w);
            weights.push_back(g);
        }
    }
    double one_err = 0.0, three_err = 0.0, one_sum = 0.0, three_sum = 0.0;
    int points = 0;
    for (size_t i = 0; i < hair.points.size(); i += hair.points.size() / 60) {
        glm::vec3 p = hair.points[i];
        double mean = 0.0, wsum = 0.0;
        for (size_t d = 0; d < dirs.size(); ++d) {
            mean += weights[d] * transmittance_along(v, p, dirs[d], 0.0f, sigma);
            wsum += weights[d];
        }
        mean /= wsum;
        double one = lobe_transmittance(v, p, xi, lambda, sigma, 1),
               three = lobe_transmittance(v, p, xi, lambda, sigma, 3);
        one_err += std::abs(one - mean), three_err += std::abs(three - mean);
        one_sum += one - mean, three_sum += three - mean;
        ++points;
    }
    std::printf("lambda %.1f over %d hair points and %zu lobe directions: one cone %+.4f (mean abs %.4f), three "
                "cones %+.4f (%.4f) from the lobe's mean of exp\n",
                lambda, points, dirs.size(), one_sum / points, one_err / points, three_sum / points,
                three_err / points);
    // measured: one cone +0.026 (mean abs 0.033), three -0.002 (0.021); on this sparse head the one cone's
    // mip-filtered depth errs bright, on the default scene's dense hair dark (docs/rendering.md)
    EXPECT_LT(three_err, 0.75 * one_err);
    EXPECT_LT(std::abs(three_sum), 0.5 * std::abs(one_sum));
    // narrow: one march either way
    const glm::vec3 p = hair.points[hair.points.size() / 2];
    EXPECT_EQ(lobe_transmittance(v, p, xi, 0.05f, sigma, 3), lobe_transmittance(v, p, xi, 0.05f, sigma, 1));
    EXPECT_THROW(lobe_transmittance(v, p, xi, lambda, sigma, 7), InputError);
}

TEST(Transmittance, LightFromAnEmptySideIsUnshadowed) {
    Slab slab = make_slab(0.04f, 25, 0.0012f);
    DensityOptions o;
    o.resolution = 64;
    DensityVolume v = build_density_volume(slab.hair, o);
    TransmittanceOptions to;
    to.max_grid = 32;
    std::vector<SrbfLight> lights = {{glm::vec3(0, 0, 1), 0.3f, glm::vec3(1.0f)},
                                     {glm::vec3(0, 0, -1), 0.3f, glm::vec3(1.0f)}};
    TransmittanceGrid g = effective_transmittance(v, lights, to);
    ASSERT_LE(std::max({g.dims.x, g.dims.y, g.dims.z}), 32);
    std::vector<bool> marched = marched_voxels(v, g);
    const std::vector<float>& level = v.levels[size_t(g.density_level)];
    int x = g.dims.x / 2, y = g.dims.y / 2;
    auto at = [&](int z) { return size_t(x) + size_t(g.dims.x) * (size_t(y) + size_t(g.dims.y) * size_t(z)); };
    int top = -1, empty = -1; // the highest voxel with density on the middle column, the first empty one above
    for (int z = 0; z < g.dims.z; ++z)
        if (level[at(z)] > 0.0f) top = z;
    ASSERT_GE(top, 0);
    for (int z = top + 1; z < g.dims.z && empty < 0; ++z)
        if (level[at(z)] == 0.0f) empty = z;
    ASSERT_GT(empty, 0);
    ASSERT_TRUE(marched[at(empty)]);
    EXPECT_EQ(g.at(x, y, empty, 0), 1.0f);
    float centre = g.origin.z + (float(top) + 0.5f) * g.voxel;
    float share = std::clamp((slab.half_thick - centre) / (2.0f * slab.half_thick), 0.0f, 1.0f);
    EXPECT_GT(g.at(x, y, top, 0), std::exp(-to.extinction * slab.tau * share) - 0.05f) << "share " << share;
    EXPECT_LT(g.at(x, y, empty, 1), std::exp(-0.9f * to.extinction * slab.tau)); // from below: through the slab
    EXPECT_LT(g.marched_voxels, size_t(g.dims.x) * g.dims.y * g.dims.z);
}

TEST(Transmittance, SameResultForAnyThreadCount) {
    DensityVolume v = build_density_volume(small_head(600), DensityOptions{48, 2});
    std::vector<SrbfLight> lights = studio_lights(7);
    TransmittanceOptions a, b, c;
    a.threads = 1, b.threads = 3, c.threads = 0;
    std::vector<double> seen;
    TransmittanceGrid ga = effective_transmittance(v, lights, a, [&](const std::string& stage, double f) {
        EXPECT_EQ(stage, "transmittance");
        seen.push_back(f);
    });
    TransmittanceGrid gb = effective_transmittance(v, lights, b), gc = effective_transmittance(v, lights, c);
    EXPECT_EQ(ga.values, gb.values);
    EXPECT_EQ(ga.values, gc.values);
    ASSERT_FALSE(seen.empty());
    EXPECT_EQ(seen.back(), 1.0);
    for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
    for (float t : ga.values) ASSERT_TRUE(t >= 0.0f && t <= 1.0f) << t;
    EXPECT_EQ(ga.lights, 7);
    EXPECT_EQ(ga.values.size(), size_t(ga.dims.x) * ga.dims.y * ga.dims.z * 7);
}

TEST(Transmittance, RejectsBadOptions) {
    DensityVolume v = build_density_volume(small_head(50), DensityOptions{32, 2});
    std::vector<SrbfLight> lights = studio_lights(2);
    TransmittanceOptions o;
    o.extinction = -1.0f;
    EXPECT_THROW(effective_transmittance(v, lights, o), InputError);
    o.extinction = 1.0f, o.max_grid = 65;
    EXPECT_THROW(effective_transmittance(v, lights, o), InputError);
    EXPECT_THROW(transmittance_along(v, glm::vec3(0.0f), glm::vec3(0, 1, 0), 0.0f, NAN), InputError);
    EXPECT_THROW(build_density_volume(StrandSet{}), InputError);
    EXPECT_THROW(build_density_volume(small_head(50), DensityOptions{3, 2}), InputError);
    // zero extinction: no shadow at all
    o.extinction = 0.0f, o.max_grid = 64;
    for (float t : effective_transmittance(v, lights, o).values) ASSERT_EQ(t, 1.0f);
}

} // namespace
} // namespace hairshade
