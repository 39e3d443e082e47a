// `hairshade render --method pathtrace`: scene -> Embree path tracer -> atomic EXR/PNG, rays/s, error estimate.
#include "pathtrace_command.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "input_error.h"
#include "io/file_names.h"
#include "pathtrace/fibre_sampling.h"
#include "pathtrace/path_tracer.h"
#include "pathtrace_scene.h"
#include "scene/scene.h"

namespace hairshade {

namespace {

// A whole number option in [lo, hi]: InputError naming it otherwise ("--spp must be a whole number 1 ..
// 1000000 (got "abc")").
long long parse_count(const char* flag, const std::string& text, long long lo, long long hi) {
    size_t used = 0;
    long long v = 0;
    bool ok = !text.empty();
    try {
        v = ok ? std::stoll(text, &used) : 0;
    } catch (const std::exception&) {
        ok = false;
    }
    if (!ok || used != text.size() || v < lo || v > hi)
        throw InputError(std::string(flag) + " must be a whole number " + std::to_string(lo) + " .. " +
                         std::to_string(hi) + " (got \"" + text + "\")");
    return v;
}

} // namespace

int run_pathtrace(const RenderOptions& o, nlohmann::json j) {
    const std::string ext = lower_extension(o.out);
    PathTraceSettings pt;
    if (!o.spp.empty()) pt.spp = int(parse_count("--spp", o.spp, 1, 1000000));
    if (!o.max_depth.empty()) pt.max_depth = int(parse_count("--max-depth", o.max_depth, 1, 1000));
    if (!o.seed.empty()) pt.seed = uint64_t(parse_count("--seed", o.seed, 0, std::numeric_limits<long long>::max()));
    if (!o.threads.empty()) pt.threads = int(parse_count("--threads", o.threads, 0, 1024));
    if (!o.pixel_filter.empty()) pt.filter = parse_pixel_filter(o.pixel_filter);

    const std::string scene_path = o.scene.empty() ? default_scene_path() : o.scene;
    const PathTraceFrame f =
        path_trace_scene(j, directory_of(scene_path), pt, o.quiet ? ProgressFn() : stderr_progress("fitting"),
                         o.quiet ? ProgressFn() : stderr_progress("pathtrace"));
    const Scene& scene = f.scene;
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "hairshade: warning: %s\n", w.c_str());
    pt = f.settings;
    const PathTraceResult& r = f.result;
    const std::string& light_text = f.light_text;
    write_image(o.out, ext == ".png" ? f.display : r.image);

    std::printf("%dx%d pathtrace, %d spp (%s filter), max depth %d%s, seed %llu, %d threads; %zu strands, %zu "
                "segments\n",
                pt.width, pt.height, pt.spp, pixel_filter_name(pt.filter), pt.max_depth,
                pt.occlusion ? "" : " (shadows off: no occlusion or secondary rays, single scattering only)",
                (unsigned long long)pt.seed, r.threads, scene.hair.strand_count(), scene.hair.segment_count());
    std::printf("light: %s\n", light_text.c_str());
    std::printf("head: %s\n", scene.head.empty() ? "none" : scene.head_description.c_str());
    std::printf("rays: %llu in %.2f s: %.3g rays/s (scene build %.2f s)\n", (unsigned long long)r.rays, r.seconds,
                r.rays_per_second(), r.build_seconds);
    if (std::isnan(r.half_difference))
        std::printf("error estimate: needs --spp 2 or more\n");
    else
        std::printf("error estimate: %.3g%% relative L1 over the hair per pixel, %.3g%% over %dx%d pixel blocks' means "
                    "(the half-sample images differ by %.3g%% and %.3g%%; the image's error is about half that)\n",
                    100.0 * r.error_estimate(), 100.0 * r.block_error_estimate(), kErrorBlock, kErrorBlock,
                    100.0 * r.half_difference, 100.0 * r.block_half_difference);
    if (pt.occlusion && pt.max_depth > 1) {
        double top = 0.0, top_theta = 0.0;
        for (double deg = -60.0; deg <= 60.0; deg += 30.0) {
            const glm::dvec3 a = fibre_albedo(scene.params, deg * 3.14159265358979 / 180.0, pt.lobe_gains);
            if (std::max(a.x, std::max(a.y, a.z)) > top) top = std::max(a.x, std::max(a.y, a.z)), top_theta = deg;
        }
        if (top > 1.0)
            std::printf("note: the fibre's albedo (S cos theta_i over the sphere) reaches %.2f (theta_o %.0f deg): "
                        "above 1 Marschner's model gains energy at each scattering, so multiple scattering grows "
                        "with --max-depth instead of converging (shading.energy_conserving halves it; "
                        "docs/rendering.md)\n",
                        top, top_theta);
    }
    std::printf("wrote %s (%dx%d)\n", o.out.c_str(), pt.width, pt.height);
    return 0;
}

} // namespace hairshade
