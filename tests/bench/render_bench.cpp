// hairshade_render_bench: frame time of the GPU renderer per pass (pre-pass = rasterisation, shading) for
// a procedural hair, with layered copies behind it to show what the depth pre-pass buys.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include "gpu/gl_context.h"
#include "hair/procedural.h"
#include "input_error.h"
#include "render/hair_renderer.h"

using namespace hairshade;

namespace {

struct Options {
    std::string style = "head";
    int strands = 10000, segments = 27, lights = 40, width = 640, height = 480, samples = 4, frames = 3, m = 4;
    float radius = 0.02f;
    std::vector<int> layers = {1};
    bool no_prepass = false, reference = false, compare_prepass = false, quality = false, compare_ribbons = false;
    int directions = 6144;
    std::vector<float> gains = {1.0f, 1.0f, 1.0f};
    int max_shades = 4;
    std::string backend = "auto";
    std::string out_exr;       // the default configuration's linear image, hair only (no background)
    std::string method = "xu"; // the method of the timed rows: xu or table
};

FrameStats run(HairRenderer& r, const Camera& cam, const RenderSettings& s, int frames) {
    FrameStats best;
    for (int f = 0; f < frames; ++f) {
        FrameStats st = r.render(cam, s);
        if (f == 0 || st.wall_ms < best.wall_ms) best = st;
    }
    return best;
}

void print_row(const char* label, int layers, size_t segments, const FrameStats& st) {
    std::printf("%-12s %6d %9zu %10.1f %10.1f %10.1f %10.1f %10.1f %8.2f\n", label, layers, segments,
                st.prepass_wall_ms, st.shading_wall_ms, st.background_wall_ms + st.resolve_wall_ms, st.gpu_ms,
                st.wall_ms, 1000.0 / st.wall_ms);
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{"Frame time of the hair renderer, split into rasterisation (depth pre-pass) and shading"};
    app.add_option("--style", o.style, "procedural style: head or sheet");
    app.add_option("--strands", o.strands, "strands per layer");
    app.add_option("--segments", o.segments, "segments per strand");
    app.add_option("--radius", o.radius, "fibre radius (world units)");
    app.add_option("--layers", o.layers,
                   "layer counts to measure (sheet: copies 0.5 units behind; head: copies scaled 2% larger)")
        ->expected(1, 8);
    app.add_option("--lights", o.lights, "SRBF lights (studio preset)");
    app.add_option("--width", o.width);
    app.add_option("--height", o.height);
    app.add_option("--samples", o.samples, "MSAA samples");
    app.add_option("--m", o.m, "quadrature intervals");
    app.add_option("--frames", o.frames, "frames per configuration (the fastest is reported)");
    app.add_flag("--compare-prepass", o.compare_prepass,
                 "also measure the forward path, with and without its depth pre-pass");
    app.add_flag("--reference", o.reference, "also time the reference method once");
    app.add_option("--directions", o.directions, "reference directions");
    app.add_flag("--quality", o.quality,
                 "image error: max_shades 1, 2 and m = 2, 3 against max_shades 4, m = 4; with --reference, xu against "
                 "the reference");
    app.add_option("--backend", o.backend, "auto, egl or osmesa");
    app.add_option("--method", o.method,
                   "method of the timed rows: xu or table (Ren et al. 2010's convolution table; its first frame builds "
                   "the table)")
        ->check(CLI::IsMember({"xu", "table"}));
    app.add_option("--max-shades", o.max_shades, "distinct strands shaded a pixel");
    app.add_flag("--compare-ribbons", o.compare_ribbons,
                 "the visibility pass with one triangle strip a strand against two triangles a segment, alternated, "
                 "and their images' difference");
    app.add_option("--out-exr", o.out_exr,
                   "write the first layer count's linear image without background (the hair alone) to this .exr");
    app.add_option("--gains", o.gains, "lobe gains R TT TRT (a 0 skips the lobe)")->expected(3);
    CLI11_PARSE(app, argc, argv);
    try {
        std::unique_ptr<GlContext> ctx = create_headless_context(parse_backend(o.backend));
        HairRenderer r;
        std::vector<SrbfLight> lights = studio_lights(o.lights);
        r.set_lights(lights);
        auto radiance = [&](const glm::vec3& w) { return srbf_radiance(lights, w); };
        r.set_environment(equirect_image(radiance, 512, 256));
        RenderSettings s;
        s.width = o.width, s.height = o.height, s.samples = o.samples, s.quadrature_intervals = o.m;
        s.time_passes = true;
        s.method = parse_method(o.method);
        s.max_shades = o.max_shades;
        s.lobe_gains = glm::vec3(o.gains[0], o.gains[1], o.gains[2]);
        std::printf("%s, %s; %dx%d, %dx MSAA, %d lights, method %s, m = %d, best of %d frames\n", ctx->kind().c_str(),
                    ctx->info().renderer.c_str(), o.width, o.height, o.samples, o.lights, o.method.c_str(), o.m,
                    o.frames);
        std::printf("%-12s %6s %9s %10s %10s %10s %10s %10s %8s\n", "config", "layers", "segments", "prepass ms",
                    "shading ms", "other ms", "GPU ms", "wall ms", "fps");
        std::printf("(pass times: wall clock, the GPU waited for after each pass; GPU ms: the timer queries' sum)\n");
        ProceduralHair spec;
        spec.style = o.style, spec.strands = o.strands, spec.segments = o.segments, spec.radius = o.radius;
        StrandSet base = generate_hair(spec);
        Camera cam;
        cam.yaw_deg = 25.0f, cam.pitch_deg = 8.0f;
        cam.orthographic = o.style == "sheet";
        frame_bounds(cam, bounds_of(base), float(o.width) / float(o.height));
        for (int layers : o.layers) {
            StrandSet hair = base;
            for (int l = 1; l < layers; ++l) {
                StrandSet copy = base;
                for (glm::vec3& p : copy.points)
                    p = o.style == "sheet" ? p + glm::vec3(0.0f, 0.0f, -0.5f * float(l))
                                           : p * (1.0f + 0.02f * float(l));
                append_strands(hair, copy);
            }
            r.set_hair(hair);
            s.path = ShadingPath::Deferred;
            FrameStats st = run(r, cam, s, o.frames);
            print_row("deferred", layers, hair.segment_count(), st);
            // what the shading cost is per: the pixels the hair covers (no background: they are the non-zero ones)
            RenderSettings count = s;
            count.background = false;
            count.time_passes = false;
            r.render(cam, count);
            Image linear = r.read_linear();
            if (!o.out_exr.empty() && layers == o.layers.front()) write_image(o.out_exr, linear);
            size_t covered = 0;
            for (int y = 0; y < linear.height; ++y)
                for (int x = 0; x < linear.width; ++x)
                    covered += linear.at(x, y, 0) + linear.at(x, y, 1) + linear.at(x, y, 2) > 0.0f;
            std::printf("%-12s hair covers %zu pixels (%.0f%%): %.0f ns of shading per (covered pixel, light)\n", "",
                        covered, 100.0 * double(covered) / (double(o.width) * o.height),
                        1e6 * st.shading_wall_ms / (double(covered) * o.lights));
            if (s.method == ShadingMethod::Table) {
                // a parameter edit rebuilds the table in the next frame's shading pass: on a 16 x 16 image
                // that pass is the rebuild, less a pass's with the table built
                RenderSettings tiny = s;
                tiny.width = tiny.height = 16;
                r.render(cam, tiny);
                FiberParams edited;
                edited.eta += 0.01;
                r.set_params(edited);
                FrameStats rebuilt = r.render(cam, tiny);
                FrameStats steady = r.render(cam, tiny);
                std::printf("%-12s table rebuild after a parameter edit: %.0f ms (a 16x16 frame's shading %.1f ms, "
                            "then %.1f ms)\n",
                            "", rebuilt.shading_wall_ms - steady.shading_wall_ms, rebuilt.shading_wall_ms,
                            steady.shading_wall_ms);
                r.set_params(FiberParams{});
            }
            if (o.compare_prepass) {
                s.path = ShadingPath::Forward;
                s.depth_prepass = true;
                print_row("fwd prepass", layers, hair.segment_count(), run(r, cam, s, o.frames));
                s.depth_prepass = false;
                print_row("fwd no pre", layers, hair.segment_count(), run(r, cam, s, o.frames));
                s.depth_prepass = true;
                s.path = ShadingPath::Deferred;
            }
        }
        if (o.quality) {
            r.set_hair(base);
            RenderSettings q = s;
            q.background = false;
            q.max_shades = 4, q.quadrature_intervals = 4;
            FrameStats base_time = run(r, cam, q, o.frames);
            Image full = r.read_linear();
            std::printf("%-22s %10s %12s %12s\n", "against shades 4, m 4", "shading ms", "relative L1", "relative RMS");
            std::printf("%-22s %10.1f %12s %12s\n", "max_shades 4, m 4", base_time.shading_wall_ms, "-", "-");
            for (auto [shades, m] :
                 {std::pair{2, 4}, std::pair{1, 4}, std::pair{4, 3}, std::pair{4, 2}, std::pair{1, 3}}) {
                q.max_shades = shades, q.quadrature_intervals = m;
                FrameStats t = run(r, cam, q, o.frames);
                RelativeDifference e = relative_difference(r.read_linear(), full); // on the hair: background off
                char label[64];
                std::snprintf(label, sizeof label, "max_shades %d, m %d", shades, m);
                std::printf("%-22s %10.1f %12.4f %12.4f\n", label, t.shading_wall_ms, e.l1, e.rms);
            }
        }
        if (o.compare_ribbons) {
            // alternated, so that a change in the machine's load falls on both
            RenderSettings q = s;
            q.background = false;
            double best[2] = {1e30, 1e30};
            Image images[2];
            for (int round = 0; round < std::max(o.frames, 2); ++round)
                for (int t = 0; t < 2; ++t) {
                    r.set_hair(base, t == 0 ? RibbonTopology::Strips : RibbonTopology::Triangles);
                    FrameStats st = run(r, cam, q, 1);
                    best[t] = std::min(best[t], st.prepass_wall_ms);
                    if (round == 0) images[t] = r.read_linear();
                }
            RelativeDifference e = relative_difference(images[0], images[1]);
            std::printf("visibility pass: strips %.1f ms, triangles %.1f ms (triangles / strips %.2f); images: "
                        "relative L1 %.2g, RMS %.2g\n",
                        best[0], best[1], best[1] / best[0], e.l1, e.rms);
        }
        if (o.reference) {
            r.set_hair(base);
            r.set_reference_directions(cube_directions(radiance, o.directions));
            RenderSettings ref = s;
            ref.method = ShadingMethod::Reference;
            FrameStats xu = run(r, cam, s, o.frames);
            FrameStats st = r.render(cam, ref, stderr_progress("reference"));
            print_row(o.method.c_str(), 1, base.segment_count(), xu);
            print_row("reference", 1, base.segment_count(), st);
            std::printf("reference / %s wall time: %.0fx (%zu directions vs %d lights)\n", o.method.c_str(),
                        st.wall_ms / xu.wall_ms, r.direction_count(), o.lights);
            if (o.quality) {
                // the images' difference on the hair alone (background off in both)
                RenderSettings a = s, b = ref;
                a.background = b.background = false;
                a.time_passes = b.time_passes = false;
                r.render(cam, b);
                Image ref_image = r.read_linear();
                for (ShadingMethod m : {ShadingMethod::Xu, ShadingMethod::Table}) {
                    a.method = m;
                    r.render(cam, a);
                    RelativeDifference e = relative_difference(r.read_linear(), ref_image);
                    std::printf("%s against reference on the hair: relative L1 %.4f, relative RMS %.4f\n",
                                method_name(m), e.l1, e.rms);
                }
            }
        }
    } catch (const InputError& e) {
        std::fprintf(stderr, "hairshade_render_bench: %s\n", e.what());
        return 2;
    }
    return 0;
}
