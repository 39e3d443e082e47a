// `hairshade render`: scene + overrides -> context -> renderer -> atomic PNG/EXR, with a timing summary.
#include "render_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "glfw_context.h"
#include "gpu/gl_context.h"
#include "gpu/gl_driver.h"
#include "image/image.h"
#include "input_error.h"
#include "io/file_names.h"
#include "pathtrace_command.h"
#include "render/choose_lights.h"
#include "render/hair_renderer.h"
#include "render/self_shadowing.h"
#include "scene/scene.h"
#include "scene_frame.h"

namespace hairshade {

namespace {

const SettingSpec<RenderSettings>& render_key(const char* key) { return *find_setting(render_settings_spec(), key); }

// The names of a choice render key ("xu", "reference").
std::vector<std::string> choices_of(const char* key) {
    const auto& choice = std::get<ChoiceField<RenderSettings>>(render_key(key).field);
    std::vector<std::string> names;
    for (int i = 0; i < choice.count; ++i) names.push_back(choice.name(i));
    return names;
}

// "--width" and "--height": a render key's range, checked by CLI11 before the scene is read.
void add_size_option(CLI::App* cmd, const char* flag, int& value, const char* key) {
    const SettingSpec<RenderSettings>& spec = render_key(key);
    cmd->add_option(flag, value,
                    std::string(spec.meaning) + " in pixels, " + spec.range.text("") + " (render." + key +
                        "; the scene's when not given)")
        ->check(CLI::Range(int(spec.range.min), int(spec.range.max)));
}

} // namespace

CLI::App* add_render_command(CLI::App& app, RenderOptions& o) {
    CLI::App* cmd =
        app.add_subcommand("render", "Render a scene headless to PNG (tone-mapped 8-bit sRGB) or EXR (linear float)");
    cmd->add_option("--scene", o.scene, "scene file (JSON; see data/scenes/default.json, which is used without it)");
    cmd->add_option(
        "--hair", o.hair,
        "hair: a file (.hair, Cem Yuksel's; .data, USC-HairSalon's) or procedural:STYLE, STYLE one of head, "
        "straight, wavy, curly, sheet (the scene's other hair.procedural keys kept)");
    cmd->add_option("--env", o.env,
                    "the lights: an environment map (.exr or .hdr, latitude-longitude 2:1; lights.env), fitted with "
                    "lights.count SRBF lights through the fit cache; or a lights file (.json, as fit-env writes: "
                    "{\"srbf\": [{\"xi\", \"lambda\", \"L\"}]}; lights.file)");
    cmd->add_option("--lights", o.lights,
                    "number of SRBF lights (lights.count), 1 .. 128: those fitted to the scene's environment map, or "
                    "of the studio preset; not for a lights file")
        ->check(CLI::Range(1, 128));
    std::vector<std::string> methods = choices_of("method");
    cmd->add_option("--method", o.method,
                    "shading method, one of " + CLI::detail::join(methods, ", ") +
                        " (render.method; the scene's when not given, " +
                        setting_value_text(render_key("method"), RenderSettings{}) + " by default). " +
                        render_key("method").meaning +
                        " Or pathtrace: the CPU path tracer (Embree; the ground truth), render.method \"pathtrace\" "
                        "in a scene or --set; it runs before and without the GL renderer, so render.* keys of "
                        "the GL passes do not apply; shadows.enabled=false turns its occlusion and secondary rays "
                        "off (single scattering, as reference without shadows)")
        ->check(CLI::IsMember([&] {
            methods.push_back("pathtrace");
            return methods;
        }()));
    add_size_option(cmd, "--width", o.width, "width");
    add_size_option(cmd, "--height", o.height, "height");
    cmd->add_option("--backend", o.backend,
                    "GL context: auto (EGL, then OSMesa; never a window), egl, osmesa, or glfw (a hidden window; needs "
                    "a display)")
        ->check(CLI::IsMember({"auto", "egl", "osmesa", "glfw"}));
    cmd->add_option("--set", o.overrides,
                    "override: a parameter (eta=1.6, sigma_a=0.3,0.5,1.2; `hairshade params` lists them) or a scene "
                    "key (render.exposure=1, camera.yaw_deg=40, lights.count=8; `hairshade settings` lists the "
                    "render, camera and shadows keys); repeatable; applied after the options above")
        ->take_all();
    cmd->add_option("--out", o.out, "output image, .png or .exr (written atomically)")->required();
    cmd->add_flag(
        "--shadows", o.shadows,
        "self-shadowing on (the effective transmittance of each light; the same as --set shadows.enabled=true)");
    cmd->add_flag("--quiet", o.quiet, "no progress on stderr");
    cmd->add_option("--budget", o.budget,
                    "error budget E, a relative L1 over the hair in [0, 1] (0.05 = 5%; render.error_budget): render "
                    "the cheapest configuration whose probe render (the scene at 96 pixels wide) stays within E of "
                    "the scene's full configuration, choosing the lights, method, shades, m, level of detail, lobes, "
                    "multiple scattering and shadow grid; prints what it chose, the probe's error and time. 0: the "
                    "full configuration (no probe); without it, the scene's render.error_budget");
    cmd->add_option("--spp", o.spp,
                    "pathtrace: samples a pixel, 1 .. 1000000 (default 16); the even and odd samples make two "
                    "half images whose difference over the hair is the printed error estimate");
    cmd->add_option("--max-depth", o.max_depth,
                    "pathtrace: scattering events a path, 1 .. 1000 (default 8; 1 is single scattering with "
                    "ray-traced shadows); Russian roulette from the third");
    cmd->add_option("--seed", o.seed, "pathtrace: the seed of every pixel's random stream (default 1)");
    cmd->add_option("--threads", o.threads,
                    "pathtrace: threads, 0 = every core (default); the image does not depend on it");
    cmd->add_option("--pixel-filter", o.pixel_filter,
                    "pathtrace: box (default: uniform over each pixel, the box filter the raster's 4x MSAA "
                    "samples) or msaa4 (only the raster's four sample points, edges covered as it covers them)");
    return cmd;
}

namespace {

nlohmann::json scene_with_options(const RenderOptions& o) {
    nlohmann::json j = read_scene_file(o.scene.empty() ? default_scene_path() : o.scene);
    if (!o.hair.empty()) {
        const std::string prefix = "procedural:";
        if (o.hair.rfind(prefix, 0) == 0) {
            nlohmann::json procedural = j["hair"].value("procedural", nlohmann::json::object());
            procedural["style"] = o.hair.substr(prefix.size());
            j["hair"] = {{"procedural", procedural}};
        } else {
            // paths on the command line are the user's: relative to the working directory
            j["hair"] = {{"file", o.hair[0] == '/' ? o.hair : std::filesystem::absolute(o.hair).string()}};
        }
    }
    if (!o.env.empty()) {
        std::string ext = lower_extension(o.env);
        // paths on the command line are the user's: relative to the working directory
        std::string path = o.env[0] == '/' ? o.env : std::filesystem::absolute(o.env).string();
        if (ext == ".json")
            j["lights"] = {{"file", path}};
        else
            j["lights"] = {{"env", path}}; // a map, fitted
    }
    if (o.lights > 0) {
        nlohmann::json& lights = j["lights"];
        if (lights.contains("file") || lights.contains("srbf"))
            throw InputError("--lights sets the number of SRBFs fitted (or of the preset), but this scene's lights are "
                             "a fixed list");
        lights["count"] = o.lights;
    }
    if (!o.method.empty()) j["render"]["method"] = o.method;
    if (o.shadows) j["shadows"]["enabled"] = true;
    if (o.width > 0) j["render"]["width"] = o.width;
    if (o.height > 0) j["render"]["height"] = o.height;
    if (!o.budget.empty()) apply_override(j, "render.error_budget=" + o.budget);
    for (const std::string& s : o.overrides) apply_override(j, s);
    return j;
}

std::unique_ptr<GlContext> make_context(const std::string& backend, int width, int height) {
    Backend b = parse_backend(backend);
    if (b == Backend::Glfw) return create_glfw_context(width, height, false, "hairshade render");
    return create_headless_context(b);
}

} // namespace

int run_render(const RenderOptions& o) {
    std::string ext = lower_extension(o.out);
    if (ext != ".png" && ext != ".exr") throw InputError("--out " + o.out + ": the output must be .png or .exr");
    nlohmann::json j = scene_with_options(o);
    if (wants_pathtrace(j)) return run_pathtrace(o, j);
    for (const auto& [flag, value] : {std::pair<const char*, const std::string&>{"--spp", o.spp},
                                      {"--max-depth", o.max_depth},
                                      {"--seed", o.seed},
                                      {"--threads", o.threads},
                                      {"--pixel-filter", o.pixel_filter}})
        if (!value.empty()) throw InputError(std::string(flag) + " is an option of --method pathtrace");
    ProgressFn fit_progress = o.quiet ? ProgressFn() : stderr_progress("fitting SRBF lights");
    // the context first: choosing the number of lights (lights.count "auto") renders
    std::unique_ptr<GlContext> context = make_context(o.backend, 64, 64);
    std::string budget_line;
    Scene scene =
        build_scene_within_budget(j, directory_of(o.scene.empty() ? default_scene_path() : o.scene), fit_progress,
                                  o.quiet ? ProgressFn() : stderr_progress("error budget"), &budget_line);
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "hairshade: warning: %s\n", w.c_str());
    const RenderSettings& rs = scene.render;
    HairRenderer renderer;
    SelfShadowing shadowing;
    FrameStats st =
        render_scene_frame(renderer, shadowing, scene, o.quiet ? ProgressFn() : stderr_progress("self-shadowing"),
                           o.quiet ? ProgressFn() : stderr_progress("shading"));
    write_image(o.out, ext == ".png" ? renderer.read_display() : renderer.read_linear());

    const GlInfo& gl = context->info();
    std::printf("%dx%d %s, %zu %s, %zu strands, %zu segments, %dx MSAA; %s, %s\n", rs.width, rs.height,
                method_name(rs.method),
                shades_srbf_lights(rs.method) ? renderer.light_count() : renderer.direction_count(),
                shades_srbf_lights(rs.method) ? "SRBF lights" : "environment directions", scene.hair.strand_count(),
                scene.hair.segment_count(), st.samples, context->kind().c_str(), gl.renderer.c_str());
    if (st.gpu_timed)
        std::printf(
            "frame: GPU %.1f ms (background %.1f, depth pre-pass %.1f, shading %.1f, resolve %.1f), wall %.1f ms\n",
            st.gpu_ms, st.background_ms, st.prepass_ms, st.shading_ms, st.resolve_ms, st.wall_ms);
    else
        std::printf("frame: wall %.1f ms (no GPU time: %s)\n", st.wall_ms,
                    software_gl(gl.renderer) ? "a software rasteriser's timer queries do not measure it"
                                             : "this driver has no timer queries");
    if (!budget_line.empty()) std::printf("%s\n", budget_line.c_str());
    std::printf("lights: %s\n", scene.lights_description.c_str());
    std::printf("head: %s\n", scene.head_description.c_str());
    if (scene.shadows.enabled) {
        const DensityVolume& v = shadowing.volume();
        const TransmittanceGrid& g = shadowing.grid();
        std::printf("shadows: extinction %.2f; density %dx%dx%d (%d levels) in %.2f s, transmittance %dx%dx%d x %d "
                    "lights in %.2f s\n",
                    scene.shadows.extinction, v.dims.x, v.dims.y, v.dims.z, v.level_count(),
                    shadowing.density_seconds(), g.dims.x, g.dims.y, g.dims.z, g.lights,
                    shadowing.transmittance_seconds());
    }
    std::printf("wrote %s (%dx%d)\n", o.out.c_str(), rs.width, rs.height);
    return 0;
}

} // namespace hairshade
