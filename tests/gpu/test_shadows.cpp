// Self-shadowing in rendered images (EGL, llvmpipe): the hair's interior darker than its lit rim (golden),
// xu and the reference comparable with shadowing on, the transmittance view, parameter edits that never
// recompute it, and the errors of a transmittance that does not fit the lights.
#include <gtest/gtest.h>

#include <algorithm>
#include <deque>

#include "glsl_mirror.h"
#include "golden.h"
#include "gpu/gl_context.h"
#include "hair/procedural.h"
#include "input_error.h"
#include "render/camera.h"
#include "srbf/srbf_lights.h"
#include "image/env_sampling.h"
#include "render/hair_renderer.h"
#include "render/self_shadowing.h"

namespace hairshade {
namespace {

double luminance(const Image& im, int x, int y) {
    return double(sl::hs_luminance(glm::vec3(im.at(x, y, 0), im.at(x, y, 1), im.at(x, y, 2))));
}

// Mean luminance of hair pixels at most 2 pixels from the silhouette (the rim) and at least 6 from it
// (the interior), by a breadth-first distance from the pixels with no hair.
std::pair<double, double> rim_and_interior(const Image& linear) {
    int w = linear.width, h = linear.height;
    std::vector<int> dist(size_t(w) * h, -1);
    std::deque<int> queue;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (luminance(linear, x, y) <= 0.0) dist[size_t(y) * w + x] = 0, queue.push_back(y * w + x);
    while (!queue.empty()) {
        int i = queue.front();
        queue.pop_front();
        int x = i % w, y = i / w;
        const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
        for (int k = 0; k < 4; ++k)
            if (nx[k] >= 0 && ny[k] >= 0 && nx[k] < w && ny[k] < h && dist[size_t(ny[k]) * w + nx[k]] < 0) {
                dist[size_t(ny[k]) * w + nx[k]] = dist[size_t(i)] + 1;
                queue.push_back(ny[k] * w + nx[k]);
            }
    }
    double rim = 0.0, interior = 0.0;
    int n_rim = 0, n_interior = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int d = dist[size_t(y) * w + x];
            if (d >= 1 && d <= 2) rim += luminance(linear, x, y), ++n_rim;
            if (d >= 6) interior += luminance(linear, x, y), ++n_interior;
        }
    return {rim / std::max(n_rim, 1), interior / std::max(n_interior, 1)};
}

class Shadows : public ::testing::Test {
protected:
    void SetUp() override {
        ctx = create_headless_context(Backend::Auto);
        renderer = std::make_unique<HairRenderer>();
        ProceduralHair spec;
        spec.strands = 3000, spec.segments = 20, spec.radius = 0.02f;
        hair = generate_hair(spec);
        lights = studio_lights(5);
        renderer->set_hair(hair);
        renderer->set_lights(lights);
        renderer->set_params(FiberParams{});
        settings.width = 128, settings.height = 96, settings.background = false;
        camera.yaw_deg = 25.0f, camera.pitch_deg = 8.0f;
        frame_bounds(camera, bounds_of(hair), 128.0f / 96.0f);
        options.enabled = true;
        shadowing.update(hair, lights, options);
        renderer->set_shadowing(&shadowing.volume(), &shadowing.grid(), options.extinction);
    }
    Image render(const RenderSettings& s) {
        renderer->render(camera, s);
        return renderer->read_linear();
    }
    std::unique_ptr<GlContext> ctx;
    std::unique_ptr<HairRenderer> renderer;
    StrandSet hair;
    std::vector<SrbfLight> lights;
    RenderSettings settings;
    Camera camera;
    ShadowOptions options;
    SelfShadowing shadowing;
};

// The rim and interior are compared through the darkening (shadowed / unshadowed per pixel), because
// the silhouette's pixels are only partly covered: without shadowing the rim's mean is the lower one.
TEST_F(Shadows, InteriorGetsDarkerThanTheLitRim) {
    Image lit = render(settings);
    RenderSettings on = settings;
    on.shadows = true;
    Image shadowed = render(on);
    Image darkening(lit.width, lit.height, 3);
    for (size_t i = 0; i < lit.pixels.size(); ++i)
        darkening.pixels[i] = lit.pixels[i] > 1e-6f ? shadowed.pixels[i] / lit.pixels[i] : 0.0f;
    auto [rim0, in0] = rim_and_interior(lit);
    auto [rim1, in1] = rim_and_interior(shadowed);
    auto [rim_kept, in_kept] = rim_and_interior(darkening);
    std::printf("[ shadows  ] mean luminance without: rim %.4f interior %.4f; with: rim %.4f interior %.4f; "
                "light kept: rim %.3f interior %.3f\n",
                rim0, in0, rim1, in1, rim_kept, in_kept);
    EXPECT_LT(in_kept, 0.75 * rim_kept); // the interior loses much more of its light than the rim
    EXPECT_LT(in1 / rim1, 0.8 * in0 / rim0);
    EXPECT_GT(rim_kept, 0.5); // the lit rim keeps most of it
    // the golden image of the shadowed head (display-encoded)
    on.background = true;
    renderer->set_environment(equirect_image([&](const glm::vec3& w) { return srbf_radiance(lights, w); }, 256, 128));
    renderer->render(camera, on);
    EXPECT_TRUE(matches_golden(renderer->read_display(), "head_shadowed", 3.0f / 255.0f, 0.0075));
}

TEST_F(Shadows, ParameterEditsDoNotTouchTheTransmittance) {
    RenderSettings on = settings;
    on.shadows = true;
    FiberParams blond;
    blond.sigma_a = {0.15, 0.25, 0.45};
    renderer->set_params(blond);
    Image a = render(on);
    EXPECT_FALSE(shadowing.update(hair, lights, options)); // nothing changed: nothing recomputed
    std::vector<SrbfLight> brighter = lights;
    for (SrbfLight& l : brighter) l.L *= 2.0f; // amplitudes do not shadow
    EXPECT_FALSE(shadowing.update(hair, brighter, options));
    std::vector<SrbfLight> moved = lights;
    moved[0].xi = glm::normalize(moved[0].xi + glm::vec3(0.3f, 0.0f, 0.0f));
    EXPECT_TRUE(shadowing.update(hair, moved, options)); // a light that moved does
    EXPECT_TRUE(shadowing.update(hair, lights, options));
    renderer->set_shadowing(&shadowing.volume(), &shadowing.grid(), options.extinction);
    Image b = render(on);
    EXPECT_EQ(a.pixels, b.pixels); // the same transmittance again
}

TEST_F(Shadows, TransmittanceViewShowsValuesInZeroToOne) {
    RenderSettings view = settings;
    view.shadows = true, view.view = RenderView::Transmittance;
    Image t = render(view);
    double lo = 1.0, hi = 0.0;
    for (int y = 0; y < t.height; ++y)
        for (int x = 0; x < t.width; ++x)
            if (luminance(t, x, y) > 0.0) lo = std::min(lo, luminance(t, x, y)), hi = std::max(hi, luminance(t, x, y));
    std::printf("[ shadows  ] transmittance view: %.3f .. %.3f over the hair\n", lo, hi);
    EXPECT_GT(lo, 0.0);
    EXPECT_LE(hi, 1.0 + 1e-3);
    EXPECT_LT(lo, 0.5); // the interior is shadowed
    // the rim towards the lights hardly: the most-lit pixel kept 0.81+ of the lights' power with one cone a light,
    // 0.76 since wide lights average exp over three cones of their lobe (shadows.lobe_samples, issue 14), which
    // see part of a wide lobe blocked even from the rim; the bound moved from 0.8 to 0.7
    EXPECT_GT(hi, 0.7);
}

// The effective transmittance exp(-sigma tau~) of a cone-averaged depth is the approximation, and where
// it fails is tested on purpose: for narrow lights xu with shadowing stays as close to the reference (a
// thin-ray transmittance per direction) as without it; for wide lights the gap grows (exp of a mean depth
// is darker than the mean of exp, by Jensen, yet xu comes out brighter: the cause is not yet measured). Measured (64 x 48, 6,144 directions; the test uses
// 1,536 for time), relative L1
// without / with shadowing: lambda 0.05: 0.054 / 0.067; 0.15: 0.050 / 0.063; 0.4: 0.035 / 0.106; the
// studio set of 5 (up to lambda 1.4): 0.032 / 0.191, xu 8% brighter in the mean.
TEST_F(Shadows, XuAndTheReferenceStayComparableForNarrowLightsAndPartForWideOnes) {
    RenderSettings s = settings;
    s.width = 64, s.height = 48;
    frame_bounds(camera, bounds_of(hair), 64.0f / 48.0f);
    RenderSettings ref = s;
    ref.method = ShadingMethod::Reference;
    auto errors = [&](float lambda) {
        std::vector<SrbfLight> ls = lights;
        for (SrbfLight& l : ls) l.L *= (l.lambda * l.lambda) / (lambda * lambda), l.lambda = lambda; // same power
        renderer->set_lights(ls);
        renderer->set_reference_directions(
            cube_directions([&](const glm::vec3& w) { return srbf_radiance(ls, w); }, 1536));
        SelfShadowing sh;
        sh.update(hair, ls, options);
        renderer->set_shadowing(&sh.volume(), &sh.grid(), options.extinction);
        RenderSettings a = s, b = ref;
        double off = relative_difference(render(a), render(b)).l1;
        a.shadows = b.shadows = true;
        double on = relative_difference(render(a), render(b)).l1;
        std::printf("[ shadows  ] lights of lambda %.2f: xu vs reference %.4f without shadowing, %.4f with\n", lambda,
                    off, on);
        return std::make_pair(off, on);
    };
    auto [narrow_off, narrow_on] = errors(0.15f);
    EXPECT_LT(narrow_on, narrow_off + 0.03);
    auto [wide_off, wide_on] = errors(0.6f);
    EXPECT_GT(wide_on - wide_off, narrow_on - narrow_off); // the approximation's known failure grows with width
    EXPECT_LT(wide_on, 0.25);
}

TEST_F(Shadows, TransmittanceForOtherLightsIsRefused) {
    RenderSettings on = settings;
    on.shadows = true;
    renderer->set_lights(studio_lights(7));
    try {
        renderer->render(camera, on);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("computed for 5 lights, but 7"), std::string::npos) << e.what();
    }
    renderer->set_shadowing(nullptr, nullptr, 0.0f);
    try {
        renderer->render(camera, on);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no transmittance"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace hairshade
