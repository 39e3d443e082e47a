// Golden images of HairRenderer on EGL (llvmpipe): a head, blond, TRT alone, a sheet, the reference method.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "golden.h"
#include "gpu/gl_context.h"
#include "hair/procedural.h"
#include "render/hair_renderer.h"

namespace hairshade {
namespace {

// Two-level tolerance of the golden comparison. llvmpipe renders the same frame bit for bit run after run
// (regenerated twice and rerun: identical files), so these only absorb a driver or compiler update that
// moves rounding: a channel fails beyond 3/255 (three 8-bit steps, far below the change a lobe or a
// parameter makes), and up to 0.75% of the pixels may fail (122 of a 128 x 128 image: a few strand edges
// whose MSAA samples flip) before the image counts as changed.
constexpr float kChannelThreshold = 3.0f / 255.0f;
constexpr double kAllowedFailingFraction = 0.0075;

// What a golden frame is made of.
struct GoldenScene {
    StrandSet hair;
    std::vector<SrbfLight> lights = studio_lights(5);
    FiberParams params;
    Camera camera;
    RenderSettings settings;
    int reference_directions = 0; // > 0: the reference method over this many cube-map directions
};

struct RenderedFrame {
    Image display; // display-encoded, [0, 1]
    Image linear;  // linear radiance
};

StrandSet small_head() {
    ProceduralHair spec;
    spec.style = "head";
    spec.strands = 1500;
    spec.segments = 20;
    spec.radius = 0.02f;
    return generate_hair(spec);
}

StrandSet small_sheet() {
    ProceduralHair spec;
    spec.style = "sheet";
    spec.strands = 600;
    spec.segments = 12;
    spec.radius = 0.02f;
    return generate_hair(spec);
}

RenderSettings settings_of_size(int width, int height) {
    RenderSettings s;
    s.width = width;
    s.height = height;
    return s;
}

// The head seen in perspective from 25 degrees to the right, a little from above, framed by its bounds.
GoldenScene head_scene() {
    GoldenScene g;
    g.hair = small_head();
    g.settings = settings_of_size(128, 128);
    g.camera.yaw_deg = 25.0f;
    g.camera.pitch_deg = 8.0f;
    frame_bounds(g.camera, bounds_of(g.hair), 1.0f);
    return g;
}

RenderedFrame render_on_egl(const GoldenScene& g) {
    std::unique_ptr<GlContext> context = create_headless_context(Backend::Egl);
    HairRenderer renderer;
    renderer.set_hair(g.hair);
    renderer.set_lights(g.lights);
    renderer.set_params(g.params);
    auto radiance = [&](const glm::vec3& w) { return srbf_radiance(g.lights, w); };
    renderer.set_environment(equirect_image(radiance, 256, 128));
    if (g.reference_directions > 0)
        renderer.set_reference_directions(cube_directions(radiance, g.reference_directions));
    renderer.render(g.camera, g.settings);
    return {renderer.read_display(), renderer.read_linear()};
}

bool all_finite_and_non_negative(const Image& linear) {
    return std::all_of(linear.pixels.begin(), linear.pixels.end(),
                       [](float v) { return std::isfinite(v) && v >= 0.0f; });
}

// Which pixels the hair covers, found without the renderer: every segment projected by the camera and
// stepped at a fraction of a pixel. `near_hair` grows that by `margin` pixels; outside it is background.
struct HairCoverage {
    std::vector<bool> on_hair;
    std::vector<bool> near_hair;
};

HairCoverage project_hair(const StrandSet& hair, const Camera& camera, int width, int height, int margin = 2) {
    const glm::mat4 view_projection = camera.projection(float(width) / float(height)) * camera.view();
    auto to_pixel = [&](const glm::vec3& p) {
        glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
        glm::vec2 ndc = glm::vec2(clip) / clip.w;
        return glm::vec2((0.5f * ndc.x + 0.5f) * float(width),
                         (0.5f - 0.5f * ndc.y) * float(height)); // row 0 at the top
    };
    HairCoverage c{std::vector<bool>(size_t(width) * height, false), std::vector<bool>(size_t(width) * height, false)};
    auto mark = [&](const glm::vec2& q) {
        int x = int(std::floor(q.x)), y = int(std::floor(q.y));
        if (x >= 0 && y >= 0 && x < width && y < height) c.on_hair[size_t(y) * width + x] = true;
    };
    for (size_t s = 0; s < hair.strand_count(); ++s)
        for (uint32_t i = hair.strand_start[s]; i + 1 < hair.strand_start[s + 1]; ++i) {
            glm::vec2 a = to_pixel(hair.points[i]), b = to_pixel(hair.points[i + 1]);
            int steps = 1 + int(4.0f * glm::length(b - a));
            for (int k = 0; k <= steps; ++k) mark(glm::mix(a, b, float(k) / float(steps)));
        }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (!c.on_hair[size_t(y) * width + x]) continue;
            for (int dy = -margin; dy <= margin; ++dy)
                for (int dx = -margin; dx <= margin; ++dx) {
                    int u = x + dx, v = y + dy;
                    if (u >= 0 && v >= 0 && u < width && v < height) c.near_hair[size_t(v) * width + u] = true;
                }
        }
    return c;
}

glm::dvec3 mean_colour(const Image& img, const std::vector<bool>& mask, bool inside, size_t& count) {
    glm::dvec3 sum(0.0);
    count = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            if (mask[size_t(y) * img.width + x] != inside) continue;
            sum += glm::dvec3(img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2));
            ++count;
        }
    return count ? sum / double(count) : sum;
}

// A frame that a blank, uniform, black or NaN image cannot pass: finite non-negative radiance, and the
// pixels the hair covers (by the camera's own projection) differ in mean colour, in some channel, by at
// least kMinContrast (display units) from the background away from any strand. Measured with the
// renderer of b46cbed (deferred shading): 0.11 (default head), 0.16 (blond), 0.36 (TRT only), 0.24 (sheet),
// 0.11 (reference).
constexpr double kMinContrast = 0.05;

void expect_hair_stands_out(const GoldenScene& g, const RenderedFrame& f) {
    EXPECT_TRUE(all_finite_and_non_negative(f.linear)) << "NaN, infinite or negative radiance in the linear image";
    HairCoverage coverage = project_hair(g.hair, g.camera, f.display.width, f.display.height);
    size_t hair_pixels = 0, background_pixels = 0;
    glm::dvec3 hair = mean_colour(f.display, coverage.on_hair, true, hair_pixels);
    glm::dvec3 background = mean_colour(f.display, coverage.near_hair, false, background_pixels);
    const size_t total = size_t(f.display.width) * f.display.height;
    EXPECT_GT(hair_pixels, total / 10) << "the hair should cover a good part of the frame";
    EXPECT_GT(background_pixels, total / 20) << "some background should show";
    glm::dvec3 contrast = glm::abs(hair - background);
    EXPECT_GT(std::max({contrast.r, contrast.g, contrast.b}), kMinContrast)
        << "mean colour of the hair " << hair.r << ", " << hair.g << ", " << hair.b << " vs the background "
        << background.r << ", " << background.g << ", " << background.b;
}

RenderedFrame expect_golden(const GoldenScene& g, const char* name) {
    RenderedFrame f = render_on_egl(g);
    expect_hair_stands_out(g, f);
    EXPECT_TRUE(matches_golden(f.display, name, kChannelThreshold, kAllowedFailingFraction));
    return f;
}

// The largest spread (max - min) of any display channel over the pixels at least `margin` pixels inside
// the hair's projection; 0 when there are none.
float spread_inside(const Image& img, const HairCoverage& coverage, int margin, size_t& count) {
    auto on_hair = [&](int x, int y) {
        return x >= 0 && y >= 0 && x < img.width && y < img.height && coverage.on_hair[size_t(y) * img.width + x];
    };
    float lo[3] = {1.0f, 1.0f, 1.0f}, hi[3] = {0.0f, 0.0f, 0.0f};
    count = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            bool inside = true;
            for (int dy = -margin; dy <= margin && inside; ++dy)
                for (int dx = -margin; dx <= margin && inside; ++dx) inside = on_hair(x + dx, y + dy);
            if (!inside) continue;
            ++count;
            for (int c = 0; c < 3; ++c)
                lo[c] = std::min(lo[c], img.at(x, y, c)), hi[c] = std::max(hi[c], img.at(x, y, c));
        }
    return count ? std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}) : 0.0f;
}

TEST(Golden, HeadWithDefaultParameters) { expect_golden(head_scene(), "head_default"); }

TEST(Golden, HeadBlondWithShiftedHighlight) {
    GoldenScene g = head_scene();
    g.params.sigma_a = {0.06, 0.10, 0.20};
    g.params.alpha_R_deg = -10.0;
    g.params.beta_R_deg = 5.0;
    expect_golden(g, "head_blond");
}

TEST(Golden, HeadTrtLobeOnly) {
    GoldenScene g = head_scene();
    g.settings.lobe_gains = {0.0f, 0.0f, 1.0f};
    expect_golden(g, "head_trt_only");
}

// The sheet faces the camera (yaw 0) from a little above, in orthographic projection. Every fibre then
// sees the same directions to the eye and to the (distant) lights, so the sheet is one colour inside.
TEST(Golden, SheetOrthographic) {
    GoldenScene g;
    g.hair = small_sheet();
    g.settings = settings_of_size(128, 96);
    g.camera.orthographic = true;
    g.camera.pitch_deg = 20.0f;
    frame_bounds(g.camera, bounds_of(g.hair), 128.0f / 96.0f);
    RenderedFrame f = expect_golden(g, "sheet_orthographic");
    size_t interior = 0;
    float spread = spread_inside(f.display, project_hair(g.hair, g.camera, 128, 96), 2, interior);
    EXPECT_GT(interior, size_t(128 * 96) / 4);
    EXPECT_LE(spread, 1.0f / 255.0f) << "an orthographic sheet of parallel fibres should be uniform";
}

// The reference method over 1,536 directions (16 x 16 a cube face) rather than the 6,144 of Ren et al.:
// coarser but just as deterministic, which is all a golden image needs, and 4 slices of 384 instead of 16.
TEST(Golden, HeadReferenceMethod) {
    GoldenScene g = head_scene();
    g.settings = settings_of_size(64, 64);
    g.settings.method = ShadingMethod::Reference;
    g.reference_directions = 1536;
    expect_golden(g, "head_reference");
}

} // namespace
} // namespace hairshade
