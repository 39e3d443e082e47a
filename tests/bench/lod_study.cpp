// hairshade_lod_study: what level of detail costs and saves. The default hair under the studio lights is
// rendered at shrinking image sizes with every strand and with lod_min_width_px thresholds; it prints the
// strands drawn, the wall time per pass, and the image error against all strands (relative L1 over the
// image and over 4 x 4 pixel blocks, the ratio of the image means, and the change of the hair's covered fraction).
#include <cmath>
#include <cstdio>

#include "gpu/gl_context.h"
#include "hair/procedural.h"
#include "render/camera.h"
#include "srbf/srbf_lights.h"
#include "render/hair_renderer.h"

using namespace hairshade;

namespace {

FrameStats best_of(HairRenderer& r, const Camera& c, const RenderSettings& s, int frames) {
    FrameStats best;
    for (int f = 0; f < frames; ++f) {
        FrameStats st = r.render(c, s);
        if (f == 0 || st.wall_ms < best.wall_ms) best = st;
    }
    return best;
}

} // namespace

int main() {
    std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
    ProceduralHair spec; // the default scene's hair: 10,000 strands x 27 segments, radius 0.02
    spec.strands = 10000, spec.segments = 27, spec.radius = 0.02f;
    StrandSet hair = generate_hair(spec);
    HairRenderer r;
    r.set_hair(hair);
    r.set_params(FiberParams{});
    r.set_lights(studio_lights(16));
    std::printf("# %s; default hair (10,000 strands, 270,000 segments), 16 studio lights, background off, best of 3\n",
                ctx->info().renderer.c_str());
    std::printf("%-9s %8s %9s %8s %12s %11s %10s %8s %8s %8s %9s\n", "size", "min_px", "fibre_px", "strands",
                "visibility_ms", "shading_ms", "wall_ms", "rel_L1", "L1_4x4", "mean", "coverage");
    for (int width : {640, 320, 160, 96}) {
        RenderSettings s;
        s.width = width, s.height = width * 3 / 4, s.background = false, s.time_passes = true;
        Camera cam;
        cam.yaw_deg = 25.0f, cam.pitch_deg = 8.0f;
        frame_bounds(cam, bounds_of(hair), float(s.width) / float(s.height));
        Image all;
        double all_cover = 0.0;
        for (float min_px : {0.0f, 0.5f, 1.0f, 2.0f}) {
            s.lod_min_width_px = min_px;
            FrameStats st = best_of(r, cam, s, 3);
            Image im = r.read_linear();
            if (min_px == 0.0f) all = im, all_cover = covered_fraction(im);
            RelativeDifference d = relative_difference(im, all);
            RelativeDifference blocks = relative_difference(block_average(im, 4), block_average(all, 4));
            std::printf("%4dx%-4d %8.1f %9.3f %8zu %12.1f %11.1f %10.1f %8.4f %8.4f %8.4f %+9.4f\n", s.width, s.height,
                        min_px, st.fibre_width_px, st.strands_drawn, st.prepass_wall_ms, st.shading_wall_ms, st.wall_ms,
                        d.l1, blocks.l1, image_sum(im) / image_sum(all), covered_fraction(im) - all_cover);
            std::fflush(stdout);
        }
    }
    return 0;
}
