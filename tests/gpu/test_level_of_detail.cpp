// Level of detail: a thin hair far away draws a widened subset of its strands, keeping its coverage and,
// over pixel blocks, its look; a hair that is wide enough on screen draws every strand.
#include <gtest/gtest.h>

#include "gpu/gl_context.h"
#include "hair/procedural.h"
#include "render/camera.h"
#include "srbf/srbf_lights.h"
#include "render/hair_renderer.h"

namespace hairshade {
namespace {

TEST(LevelOfDetail, ThinHairDrawsAWidenedSubsetWithTheSameCoverage) {
    std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
    ProceduralHair spec;
    spec.strands = 4000, spec.segments = 16, spec.radius = 0.02f;
    StrandSet hair = generate_hair(spec);
    HairRenderer r;
    r.set_hair(hair);
    r.set_params(FiberParams{});
    r.set_lights(studio_lights(5));
    RenderSettings s;
    s.width = 128, s.height = 96, s.background = false;
    Camera cam;
    cam.yaw_deg = 25.0f;
    frame_bounds(cam, bounds_of(hair), 128.0f / 96.0f); // fibres about 0.08 px wide

    FrameStats full = r.render(cam, s);
    Image all = r.read_linear();
    EXPECT_EQ(full.strands_drawn, 4000u);
    s.lod_min_width_px = 0.5f;
    FrameStats lod = r.render(cam, s);
    Image subset = r.read_linear();
    std::printf("[ lod      ] %zu of 4000 strands (fraction %.3f); coverage %.4f -> %.4f; L1 over 4x4 blocks %.4f\n",
                lod.strands_drawn, lod.lod_fraction, covered_fraction(all), covered_fraction(subset),
                relative_difference(block_average(subset, 4), block_average(all, 4)).l1);
    EXPECT_LT(lod.strands_drawn, 1500u);
    EXPECT_GT(lod.strands_drawn, 200u);
    EXPECT_NEAR(covered_fraction(subset), covered_fraction(all), 0.01);
    // measured 0.109 here (a fixed subset: the figure is deterministic); tests/bench/lod_study.cpp has it for
    // the default hair at several sizes
    EXPECT_LT(relative_difference(block_average(subset, 4), block_average(all, 4)).l1, 0.13);

    // close up, the fibres are wide enough: every strand
    Camera near = cam;
    near.distance *= 0.05f;
    EXPECT_EQ(r.render(near, s).strands_drawn, 4000u);
}

} // namespace
} // namespace hairshade
