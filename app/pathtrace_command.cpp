// `hairshade render --method pathtrace`: scene -> Embree path tracer -> atomic EXR/PNG, rays/s, error estimate.
#include "pathtrace_command.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/gtc/matrix_inverse.hpp>

#include "image/env_sampling.h"
#include "input_error.h"
#include "io/file_names.h"
#include "pathtrace/fibre_sampling.h"
#include "pathtrace/path_tracer.h"
#include "render/cpu_shading.h"
#include "scene/scene.h"
#include "scene/scene_upload.h"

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

bool wants_pathtrace(const nlohmann::json& scene) {
    auto r = scene.find("render");
    if (r == scene.end() || !r->is_object()) return false;
    auto m = r->find("method");
    return m != r->end() && m->is_string() && m->get<std::string>() == "pathtrace";
}

int run_pathtrace(const RenderOptions& o, nlohmann::json j) {
    const std::string ext = lower_extension(o.out);
    PathTraceSettings pt;
    if (!o.spp.empty()) pt.spp = int(parse_count("--spp", o.spp, 1, 1000000));
    if (!o.max_depth.empty()) pt.max_depth = int(parse_count("--max-depth", o.max_depth, 1, 1000));
    if (!o.seed.empty()) pt.seed = uint64_t(parse_count("--seed", o.seed, 0, std::numeric_limits<long long>::max()));
    if (!o.threads.empty()) pt.threads = int(parse_count("--threads", o.threads, 0, 1024));
    if (!o.pixel_filter.empty()) pt.filter = parse_pixel_filter(o.pixel_filter);

    // the path tracer lights by the map itself, so a fitted scene needs no more than one SRBF (fast, cached)
    j["render"].erase("method");
    nlohmann::json& lights = j["lights"];
    if (lights.is_object() && lights.contains("env")) lights["count"] = 1;
    const std::string scene_path = o.scene.empty() ? default_scene_path() : o.scene;
    Scene scene = build_scene(j, directory_of(scene_path), o.quiet ? ProgressFn() : stderr_progress("fitting"));
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "hairshade: warning: %s\n", w.c_str());
    const RenderSettings& rs = scene.render;
    pt.width = rs.width, pt.height = rs.height;
    pt.occlusion = scene.shadows.enabled;
    pt.background = rs.background;
    pt.lobe_gains = rs.lobe_gains;
    validate(pt);

    // the light: the map the lights were fitted to, else the lights' own sum (as the raster's background)
    std::unique_ptr<EnvironmentLight> light;
    std::string light_text;
    const Image background = environment_background(scene); // exactly what the raster's background shows
    if (scene.environment) {
        light.reset(new EnvironmentLight(scene.environment->radiance, scene.environment->rotation_deg, background));
        light_text = scene.environment->source + " (" + std::to_string(scene.environment->radiance.width) + "x" +
                     std::to_string(scene.environment->radiance.height) + ", every texel)";
    } else {
        light.reset(new EnvironmentLight(
            equirect_image([&](const glm::vec3& w) { return srbf_radiance(scene.lights, w); }, 1024, 512), 0.0f,
            background));
        light_text = scene.lights_description + " as a 1024x512 map";
    }
    PathTraceCamera cam;
    cam.inverse_view_projection =
        glm::inverse(scene.camera.projection(float(rs.width) / float(rs.height)) * scene.camera.view());

    PathTraceResult r = path_trace(scene.hair, scene.head, scene.params, *light, cam, pt, rs.width_scale,
                                   o.quiet ? ProgressFn() : stderr_progress("pathtrace"));
    if (ext == ".png") {
        Image shown(r.image.width, r.image.height, 3);
        for (int y = 0; y < shown.height; ++y)
            for (int x = 0; x < shown.width; ++x) {
                glm::vec3 c(r.image.at(x, y, 0), r.image.at(x, y, 1), r.image.at(x, y, 2));
                glm::vec3 d = display_encode_cpu(c, rs.exposure, int(rs.tone_curve));
                for (int k = 0; k < 3; ++k) shown.at(x, y, k) = d[k];
            }
        write_image(o.out, shown);
    } else {
        write_image(o.out, r.image);
    }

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
            const glm::dvec3 a = fibre_albedo(scene.params, deg * 3.14159265358979 / 180.0);
            if (std::max(a.x, std::max(a.y, a.z)) > top) top = std::max(a.x, std::max(a.y, a.z)), top_theta = deg;
        }
        if (top > 1.0)
            std::printf("note: the fibre's albedo (S cos theta_i over the sphere) reaches %.2f (theta_o %.0f deg): "
                        "above 1 Marschner's model gains energy at each scattering, so multiple scattering grows "
                        "with --max-depth instead of converging (docs/rendering.md)\n",
                        top, top_theta);
    }
    std::printf("wrote %s (%dx%d)\n", o.out.c_str(), pt.width, pt.height);
    return 0;
}

} // namespace hairshade
