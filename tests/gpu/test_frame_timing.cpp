// Frame times: GPU time only where the driver's timer queries measure it (never on a software rasteriser).
#include <gtest/gtest.h>

#include "gpu/gl_context.h"
#include "gpu/gl_driver.h"
#include "hair/procedural.h"
#include "render/camera.h"
#include "image/env_sampling.h"
#include "srbf/srbf_lights.h"
#include "render/hair_renderer.h"

namespace hairshade {
namespace {

TEST(FrameTiming, SoftwareRasterisersAreToldByTheirRendererString) {
    for (const char* name : {"llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", "Mesa DRI swrast", "Software Rasterizer"})
        EXPECT_TRUE(software_gl(name)) << name;
    for (const char* name : {"NVIDIA GeForce RTX 4090/PCIe/SSE2", "AMD Radeon RX 7900 XTX (radeonsi, navi31)",
                             "Mesa Intel(R) UHD Graphics 630 (CFL GT2)", ""})
        EXPECT_FALSE(software_gl(name)) << name;
}

TEST(FrameTiming, GpuTimedOnlyWhereTheTimerQueriesAreReal) {
    std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
    const GlInfo& info = ctx->info();
    ProceduralHair spec;
    spec.strands = 200, spec.segments = 8;
    StrandSet hair = generate_hair(spec);
    HairRenderer r;
    r.set_hair(hair);
    r.set_lights(studio_lights(3));
    RenderSettings s;
    s.width = 64, s.height = 48;
    Camera cam;
    frame_bounds(cam, bounds_of(hair), 64.0f / 48.0f);
    for (ShadingPath path : {ShadingPath::Deferred, ShadingPath::Forward}) {
        s.path = path;
        FrameStats st = r.render(cam, s);
        std::printf("[ timing   ] %s, %s: gpu_timed %d, GPU %.2f ms, wall %.2f ms\n", info.renderer.c_str(),
                    path_name(path), st.gpu_timed ? 1 : 0, st.gpu_ms, st.wall_ms);
        EXPECT_GT(st.wall_ms, 0.0);
        if (software_gl(info.renderer)) {
            EXPECT_FALSE(st.gpu_timed) << info.renderer << "'s timer queries are no GPU time";
            EXPECT_EQ(st.gpu_ms, 0.0);
            EXPECT_EQ(st.shading_ms, 0.0);
        } else {
            EXPECT_EQ(st.gpu_timed, info.timer_queries) << info.renderer;
        }
        if (!st.gpu_timed) {
            EXPECT_EQ(st.background_ms + st.prepass_ms + st.shading_ms + st.resolve_ms, 0.0)
                << "pass times without timer queries";
        }
    }
}

} // namespace
} // namespace hairshade
