// The path tracer on hand-made scenes: the environment light's sampling, a slab of fibres in front of a
// light (seen and as a shadow on a hand-made head quad), and determinism for a seed and any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

#include "glsl_mirror.h"
#include "image/env_map.h"
#include "input_error.h"
#include "pathtrace/env_light.h"
#include "pathtrace/path_tracer.h"
#include "pathtrace/random.h"
#include "render/cpu_shading.h"
#include "image/env_sampling.h"

namespace hairshade {
namespace {

constexpr double kPiD = 3.14159265358979323846;

// A latitude-longitude image of radiance(direction), sampled at texel centres.
template <class F>
Image latlong(int width, F radiance) {
    Image img(width, width / 2, 3);
    EnvironmentMap probe;
    probe.radiance = img;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const glm::vec3 L = radiance(probe.texel_direction(x, y));
            for (int c = 0; c < 3; ++c) img.at(x, y, c) = L[c];
        }
    return img;
}

// Straight fibres along z (from z0 to z1, `points` points each) at height y, x = x0 + k spacing.
StrandSet parallel_fibres(int count, float x0, float spacing, float y, float radius, float z0 = -6.0f, float z1 = 6.0f,
                          int points = 4) {
    StrandSet s;
    s.strand_start.push_back(0);
    for (int k = 0; k < count; ++k) {
        for (int i = 0; i < points; ++i) {
            s.points.emplace_back(x0 + float(k) * spacing, y, z0 + (z1 - z0) * float(i) / float(points - 1));
            s.radius.push_back(radius);
        }
        s.strand_start.push_back(uint32_t(s.points.size()));
    }
    finalize_strands(s, "test fibres");
    return s;
}

// An orthographic camera at `eye` looking at `target`, `size` world units across.
PathTraceCamera ortho_camera(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up, float size) {
    const glm::mat4 view = glm::lookAt(eye, target, up);
    const float h = 0.5f * size;
    const glm::mat4 proj = glm::ortho(-h, h, -h, h, 0.1f, 100.0f);
    return PathTraceCamera{glm::inverse(proj * view)};
}

double mean_channel(const Image& img, int c) {
    double sum = 0.0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) sum += img.at(x, y, c);
    return sum / double(img.width * img.height);
}

TEST(EnvironmentLight, SamplesByLuminanceWithItsExactPdf) {
    const glm::vec3 sun = glm::normalize(glm::vec3(0.3f, 0.8f, -0.5f));
    const Image img = latlong(128, [&](const glm::vec3& d) {
        return glm::vec3(0.2f + 0.1f * d.y) + glm::vec3(50.0f, 40.0f, 30.0f) * float(glm::dot(d, sun) > 0.97f);
    });
    const EnvironmentLight light(img, 30.0f);
    EnvironmentMap map;
    map.radiance = img;
    double power = 0.0; // int L d omega, channel 0, from the texels
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) power += img.at(x, y, 0) * map.texel_solid_angle(y);
    Rng rng(1, 1);
    double estimate = 0.0, worst_pdf = 0.0;
    const int n = 200000;
    int bright = 0;
    for (int i = 0; i < n; ++i) {
        float pdf = 0.0f;
        const glm::vec3 d = light.sample(rng.uniform(), rng.uniform(), pdf);
        ASSERT_GT(pdf, 0.0f);
        worst_pdf = std::max(worst_pdf, std::abs(double(light.pdf(d)) / pdf - 1.0));
        estimate += light.radiance(d).x / pdf;
        // the rotation: the map's sun seen 30 degrees about +y
        bright += glm::dot(rotate_about_y(d, -30.0f), sun) > 0.97f ? 1 : 0;
    }
    estimate /= n;
    EXPECT_NEAR(estimate / power, 1.0, 0.01);
    EXPECT_LT(worst_pdf, 0.02); // pdf(d) is the density sample() drew d with (texel edges aside)
    EXPECT_GT(bright, n / 2);   // the sun holds most of the power, and is sampled most
}

// A row of black fibres (no scattering: lobe gains 0) of radius r every s in front of a white sky: the
// camera sees 1 - 2r/s of it, the fraction of its rays that miss the fibres.
TEST(PathTrace, ASlabOfFibresInFrontOfALightDarkensByTheFractionItCovers) {
    const float r = 0.05f, s = 0.25f; // covers 2r/s = 0.4
    const StrandSet slab = parallel_fibres(16, 0.0f, s, 0.0f, r);
    const EnvironmentLight sky(latlong(64, [](const glm::vec3&) { return glm::vec3(1.0f); }), 0.0f);
    PathTraceSettings st;
    st.width = st.height = 32;
    st.spp = 8;
    st.max_depth = 1;
    st.lobe_gains = glm::vec3(0.0f);
    // 2 periods across (1 world unit = 4 periods: 0.5 units), well inside the slab's 16
    const PathTraceCamera cam = ortho_camera({1.9f, 5.0f, 0.0f}, {1.9f, 0.0f, 0.0f}, {0, 0, -1}, 1.0f);
    const PathTraceResult res = path_trace(slab, HeadMesh{}, FiberParams{}, sky, cam, st);
    double coverage = 0.0;
    for (float c : res.hair_coverage) coverage += c;
    coverage /= double(res.hair_coverage.size());
    std::printf("slab seen: mean %.4f (expected %.4f), coverage %.4f\n", mean_channel(res.image, 0), 1.0 - 2 * r / s,
                coverage);
    EXPECT_NEAR(mean_channel(res.image, 0), 1.0 - 2.0 * r / s, 0.01);
    EXPECT_NEAR(coverage, 2.0 * r / s, 0.01);
}

// The same row between a small bright sun and a hand-made head (a Lambertian quad): the shadowed quad
// keeps 1 - 2r / (s cos 45 deg) of its light, and the unshadowed quad's radiance is albedo / pi times the
// sun's irradiance.
TEST(PathTrace, ASlabOfFibresShadowsAHeadQuadByTheFractionItCovers) {
    const glm::vec3 sun = glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f)); // 45 degrees from the zenith, towards +x
    const Image img =
        latlong(512, [&](const glm::vec3& d) { return glm::vec3(20.0f) * float(glm::dot(d, sun) > 0.9976f); });
    const EnvironmentLight light(img, 0.0f);
    EnvironmentMap map;
    map.radiance = img;
    double irradiance = 0.0; // sum L d omega cos, the quad's normal +y
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            irradiance += img.at(x, y, 0) * map.texel_solid_angle(y) * std::max(0.0f, map.texel_direction(x, y).y);

    HeadMesh quad;
    quad.positions = {{-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10}};
    quad.normals.assign(4, glm::vec3(0, 1, 0));
    quad.indices = {0, 1, 2, 0, 2, 3};
    quad.albedo = glm::vec3(0.5f);
    const float r = 0.05f, s = 0.3f; // fibres at height 2 over x in [0.5, 4.7]: shadows on x in [-1.5, 2.7]
    const StrandSet slab = parallel_fibres(15, 0.5f, s, 2.0f, r);
    PathTraceSettings st;
    st.width = st.height = 32;
    st.spp = 16;
    st.max_depth = 1;
    st.lobe_gains = glm::vec3(0.0f);
    // looking straight down at x in [-1.2, 0.2]: the shadow, with no fibre in view
    const PathTraceCamera cam = ortho_camera({-0.5f, 5.0f, 0.0f}, {-0.5f, 0.0f, 0.0f}, {0, 0, -1}, 1.4f);
    const PathTraceResult lit = path_trace(StrandSet{}, quad, FiberParams{}, light, cam, st);
    const PathTraceResult shadowed = path_trace(slab, quad, FiberParams{}, light, cam, st);
    const double expected_lit = 0.5 / kPiD * irradiance;
    const double covered = 2.0 * r / (s * std::cos(kPiD / 4.0));
    const double ratio = mean_channel(shadowed.image, 0) / mean_channel(lit.image, 0);
    std::printf("quad: lit %.4f (expected %.4f), shadowed/lit %.4f (expected %.4f)\n", mean_channel(lit.image, 0),
                expected_lit, ratio, 1.0 - covered);
    EXPECT_NEAR(mean_channel(lit.image, 0) / expected_lit, 1.0, 0.02);
    EXPECT_NEAR(ratio, 1.0 - covered, 0.02);
    for (float c : shadowed.hair_coverage) ASSERT_EQ(c, 0.0f); // no fibre in view: only their shadow
}

struct SmallScene {
    StrandSet hair;
    Image sky;
    PathTraceCamera cam;
    SmallScene() {
        hair = parallel_fibres(6, -0.6f, 0.24f, 0.0f, 0.06f, -1.5f, 1.5f, 6);
        for (size_t i = 0; i < hair.points.size(); ++i) hair.points[i].y += 0.15f * std::sin(3.0f * hair.points[i].z);
        sky = latlong(64, [](const glm::vec3& d) { return glm::vec3(0.5f + d.y, 0.6f, 1.0f - 0.5f * d.x); });
        cam = ortho_camera({0.0f, 0.5f, 4.0f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 2.0f);
    }
};

TEST(PathTrace, IsDeterministicForASeedAndAnyThreadCount) {
    const SmallScene sc;
    const EnvironmentLight light(sc.sky, 0.0f);
    PathTraceSettings st;
    st.width = st.height = 24;
    st.spp = 4;
    st.max_depth = 4;
    st.threads = 2;
    const PathTraceResult a = path_trace(sc.hair, HeadMesh{}, FiberParams{}, light, sc.cam, st);
    const PathTraceResult again = path_trace(sc.hair, HeadMesh{}, FiberParams{}, light, sc.cam, st);
    st.threads = 3;
    const PathTraceResult three = path_trace(sc.hair, HeadMesh{}, FiberParams{}, light, sc.cam, st);
    st.threads = 2;
    st.seed = 2;
    const PathTraceResult other = path_trace(sc.hair, HeadMesh{}, FiberParams{}, light, sc.cam, st);
    EXPECT_EQ(a.image.pixels, again.image.pixels);
    EXPECT_EQ(a.image.pixels, three.image.pixels);
    double covered = 0.0;
    for (float c : a.hair_coverage) covered += c;
    EXPECT_GT(covered, 24.0); // the strands are in view
    const double d = relative_l1_over(other.image, a.image, a.image, a.hair_coverage);
    std::printf("seed 2 against seed 1: %.3g relative L1 over the hair; rays %llu\n", d, (unsigned long long)a.rays);
    EXPECT_GT(d, 1e-3);
    EXPECT_GT(a.rays, uint64_t(24 * 24 * 4));
}

// Pixel noise that cancels within each block (a checkerboard of +-e on A and -+e on B) is all of the pixels'
// difference and none of the blocks'; a difference of whole blocks is both; block 1 is the per-pixel figure.
TEST(ErrorEstimate, BlocksSeeTheDifferenceOfBlockMeansOverTheMaskedPixels) {
    const int W = 16, H = 12; // two by two blocks of 8, the lower row partial (8 x 4)
    Image ref(W, H, 3), a(W, H, 3), b(W, H, 3);
    std::vector<float> mask(size_t(W * H), 1.0f);
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            for (int c = 0; c < 3; ++c) {
                const float e = ((x + y) % 2 == 0 ? 0.1f : -0.1f);
                ref.at(x, y, c) = 1.0f, a.at(x, y, c) = 1.0f + e, b.at(x, y, c) = 1.0f - e;
            }
    EXPECT_NEAR(relative_l1_over(a, b, ref, mask), 0.2, 1e-6);
    EXPECT_NEAR(relative_l1_over_blocks(a, b, ref, mask, 1), 0.2, 1e-6);
    EXPECT_NEAR(relative_l1_over_blocks(a, b, ref, mask, kErrorBlock), 0.0, 1e-6);
    // the top-left block 20% brighter in A: 64 of 192 pixels, so 0.2 * 64 / 192 both ways
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            for (int c = 0; c < 3; ++c) a.at(x, y, c) = b.at(x, y, c) = 1.0f;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            for (int c = 0; c < 3; ++c) a.at(x, y, c) = 1.2f;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            if (x >= 8 || y >= 8) {
                for (int c = 0; c < 3; ++c) a.at(x, y, c) = b.at(x, y, c) = 1.0f;
            }
    EXPECT_NEAR(relative_l1_over_blocks(a, b, ref, mask, kErrorBlock), 0.2 * 64.0 / 192.0, 1e-6);
    EXPECT_NEAR(relative_l1_over(a, b, ref, mask), 0.2 * 64.0 / 192.0, 1e-6);
    // pixels outside the mask count in neither sum: masking the brighter block leaves no difference
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) mask[size_t(y * W + x)] = 0.0f;
    EXPECT_EQ(relative_l1_over_blocks(a, b, ref, mask, kErrorBlock), 0.0);
    EXPECT_THROW(relative_l1_over_blocks(a, b, ref, mask, 0), InputError);
}

// Two layers of wavy fibres seen from above, filling the view, under a varying sky, with shadows, single
// scattering: the block estimate is below the per-pixel one (a block averages its pixels' independent
// noise), both fall as 1 / sqrt(spp) (4x the samples: half), and both predict the real difference between
// two seeds' images (sqrt 2 times one image's error).
TEST(PathTrace, TheBlockErrorEstimateIsBelowThePixelOneAndBothFallAsOneOverRootSpp) {
    const StrandSet upper = parallel_fibres(12, -1.1f, 0.2f, 0.0f, 0.06f, -1.5f, 1.5f, 8);
    const StrandSet lower = parallel_fibres(12, -1.0f, 0.2f, -0.15f, 0.06f, -1.5f, 1.5f, 8);
    StrandSet hair;
    hair.points = upper.points, hair.radius = upper.radius;
    hair.points.insert(hair.points.end(), lower.points.begin(), lower.points.end());
    hair.radius.insert(hair.radius.end(), lower.radius.begin(), lower.radius.end());
    for (uint32_t k = 0; k <= 24; ++k) hair.strand_start.push_back(8 * k);
    for (glm::vec3& p : hair.points) p.x += 0.05f * std::sin(4.0f * p.z);
    finalize_strands(hair, "two layers");
    const EnvironmentLight light(
        latlong(64, [](const glm::vec3& d) { return glm::vec3(0.5f + d.y, 0.6f, 1.0f - 0.5f * d.x); }), 0.0f);
    const PathTraceCamera cam = ortho_camera({0.0f, 5.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0, 0, -1}, 2.0f);
    PathTraceSettings st;
    st.width = st.height = 64; // 64 blocks of 8 x 8
    st.max_depth = 1;
    st.threads = 2;
    st.spp = 8;
    const PathTraceResult few = path_trace(hair, HeadMesh{}, FiberParams{}, light, cam, st);
    st.spp = 32;
    const PathTraceResult more = path_trace(hair, HeadMesh{}, FiberParams{}, light, cam, st);
    st.seed = 2;
    const PathTraceResult other = path_trace(hair, HeadMesh{}, FiberParams{}, light, cam, st);
    const double seeds_blocks =
        relative_l1_over_blocks(other.image, more.image, more.image, more.hair_coverage, kErrorBlock) / std::sqrt(2.0);
    const double seeds_pixels =
        relative_l1_over(other.image, more.image, more.image, more.hair_coverage) / std::sqrt(2.0);
    double covered = 0.0;
    for (float c : more.hair_coverage) covered += c;
    std::printf("coverage %.3f; 8 spp: pixel %.4f block %.4f; 32 spp: pixel %.4f block %.4f; two seeds at 32 spp / "
                "sqrt 2: pixel %.4f block %.4f\n",
                covered / double(more.hair_coverage.size()), few.error_estimate(), few.block_error_estimate(),
                more.error_estimate(), more.block_error_estimate(), seeds_pixels, seeds_blocks);
    EXPECT_GT(covered, 0.5 * double(more.hair_coverage.size()));
    EXPECT_LT(few.block_error_estimate(), 0.5 * few.error_estimate());
    EXPECT_LT(more.block_error_estimate(), 0.5 * more.error_estimate());
    EXPECT_NEAR(few.error_estimate() / more.error_estimate(), 2.0, 0.3);
    EXPECT_NEAR(few.block_error_estimate() / more.block_error_estimate(), 2.0, 0.6);
    EXPECT_NEAR(seeds_pixels / more.error_estimate(), 1.0, 0.15);
    EXPECT_NEAR(seeds_blocks / more.block_error_estimate(), 1.0, 0.4);
}

TEST(PathTrace, BadSettingsAreInputErrors) {
    PathTraceSettings st;
    st.spp = 0;
    EXPECT_THROW(validate(st), InputError);
    st.spp = 4;
    st.max_depth = 0;
    EXPECT_THROW(validate(st), InputError);
    st.max_depth = 1;
    EXPECT_NO_THROW(validate(st));
}

} // namespace
} // namespace hairshade

namespace hairshade {
namespace {

// One thick straight fibre filling the middle rows, shadows off, single scattering: every covered pixel is
// the reference method's sum over the environment's directions (its CPU mirror), L S cos theta_i d omega.
TEST(PathTrace, SingleScatteringOnAFibreIsTheReferenceIntegral) {
    const glm::vec3 sun = glm::normalize(glm::vec3(-0.4f, 0.7f, 0.6f));
    const Image img = latlong(256, [&](const glm::vec3& d) {
        const float g = std::exp(40.0f * (glm::dot(d, sun) - 1.0f)); // a soft sun, lambda ~ 0.22
        return glm::vec3(0.3f + 0.2f * d.y, 0.3f, 0.25f - 0.1f * d.x) + glm::vec3(30.0f, 25.0f, 20.0f) * g;
    });
    const EnvironmentLight light(img, 0.0f);
    EnvironmentMap map;
    map.radiance = img;
    const std::vector<EnvDirection> dirs = cube_directions(map, 24576);
    StrandSet fibre = parallel_fibres(1, 0.0f, 1.0f, 0.0f, 0.5f, -3.0f, 3.0f, 2);
    // along x instead of z
    for (glm::vec3& p : fibre.points) p = glm::vec3(p.z, p.y, p.x);
    fibre.major_axis[0] = glm::vec3(0, 1, 0);
    FiberParams params;
    PathTraceSettings st;
    st.width = st.height = 8;
    st.spp = 2048;
    st.max_depth = 1;
    st.occlusion = false;
    const PathTraceCamera cam = ortho_camera({0.0f, 0.0f, 5.0f}, {0.0f, 0.0f, 0.0f}, {0, 1, 0}, 2.0f);
    const PathTraceResult res = path_trace(fibre, HeadMesh{}, params, light, cam, st);
    SampleGeometry g;
    g.tangent = glm::vec3(1, 0, 0);
    g.major_axis = fibre.major_axis[0];
    g.wo = glm::vec3(0, 0, 1);
    const glm::vec3 expected = shade_reference_cpu(params, g, dirs, glm::vec3(1.0f));
    glm::dvec3 mean(0.0);
    int n = 0;
    for (int y = 3; y <= 4; ++y) // rows at |y| < 0.5: covered
        for (int x = 0; x < 8; ++x, ++n)
            mean += glm::dvec3(res.image.at(x, y, 0), res.image.at(x, y, 1), res.image.at(x, y, 2));
    mean /= double(n);
    std::printf("fibre: pathtrace (%.5f %.5f %.5f), reference (%.5f %.5f %.5f), estimate %.3g%%\n", mean.x, mean.y,
                mean.z, expected.x, expected.y, expected.z, 100.0 * res.error_estimate());
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c] / expected[c], 1.0, 0.02) << c;
}

} // namespace
} // namespace hairshade
