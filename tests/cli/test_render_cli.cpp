// `hairshade render` as a user runs it: a tiny PNG and EXR, and bad input of each kind (message, exit 2, no file).
#include <gtest/gtest.h>

#include "cli_run.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "gpu/gl_driver.h"
#include "image/image.h"
#include "render/camera.h"
#include "render/render_settings.h"
#include "render/self_shadowing.h"
#include "scene/budget_settings.h"

namespace hairshade {
namespace {

// Every run renders a small head, so that the cases that get as far as rendering take a fraction of a second.
const std::string kSmallScene =
    "--width 64 --height 48 --set hair.procedural.strands=300 --set hair.procedural.segments=8";

using namespace cli_test;

fs::path fresh_dir(const std::string& name) { return cli_test::fresh_dir("render_cli", name); }

// Runs `[prefix] hairshade render <kSmallScene> <args>`.
CliRun run_render(const std::string& args, const fs::path& out_dir, const std::string& prefix = "") {
    return run_hairshade("render " + kSmallScene + " " + args, out_dir, prefix);
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

void expect_rendered(const CliRun& r, const fs::path& file) {
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("frame:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("64x48"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(file.string()), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_EQ(entries_of(file.parent_path()), std::vector<std::string>{file.filename().string()})
        << "only the image should be left in the output folder";
}

TEST(RenderCli, WritesATinyPng) {
    const fs::path dir = fresh_dir("png");
    const fs::path file = dir / "x.png";
    CliRun r = run_render("--out " + file.string(), dir);
    expect_rendered(r, file);
    Image img = read_image(file.string());
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 48);
    EXPECT_GE(img.channels, 3);
    float lo = 1.0f, hi = 0.0f;
    for (float v : img.pixels) lo = std::min(lo, v), hi = std::max(hi, v);
    EXPECT_GT(hi - lo, 0.1f) << "a flat image";
}

// --budget E probes the scene, prints what it chose, the probe's error and time, and renders that; the same scene
// again takes the cached choice; --budget 0 is the full configuration without a probe. (The studio preset's 8
// lights: no fit to wait for.)
TEST(RenderCli, BudgetPrintsItsChoiceCachesItAndZeroIsTheFullConfiguration) {
    const fs::path dir = fresh_dir("budget");
    const fs::path scene = dir.parent_path() / "budget_scene.json";
    std::ofstream(scene) << R"({"lights": {"preset": "studio", "count": 8}, "shadows": {"enabled": true},
                               "shading": {"multiple_scattering": true}, "camera": {"yaw_deg": 25, "pitch_deg": 8}})";
    const fs::path cache = dir.parent_path() / "budget_cache";
    fs::remove_all(cache);
    const std::string env = "HAIRSHADE_CACHE_DIR=" + cache.string();
    const std::string lights = "--scene " + scene.string() + " ";
    CliRun r = run_render(lights + "--budget 0.05 --out " + (dir / "b.png").string(), dir, env);
    expect_rendered(r, dir / "b.png");
    EXPECT_NE(r.out.find("budget 5.0%: probe error "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("; chose "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("renders in "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("chose the full configuration"), std::string::npos) << r.out; // a cheaper one exists
    EXPECT_NE(r.err.find("probe error"), std::string::npos) << r.err;                  // a line a trial
    const fs::path again_dir = fresh_dir("budget_again");
    CliRun again = run_render(lights + "--budget 0.05 --out " + (again_dir / "b.png").string(), again_dir, env);
    expect_rendered(again, again_dir / "b.png");
    EXPECT_NE(again.out.find("(cached: "), std::string::npos) << again.out;
    EXPECT_EQ(again.err.find("probe error"), std::string::npos) << again.err;
    EXPECT_EQ(read_image((dir / "b.png").string()).pixels, read_image((again_dir / "b.png").string()).pixels);
    const fs::path full_dir = fresh_dir("budget_full");
    CliRun full = run_render(lights + "--budget 0 --out " + (full_dir / "f.png").string(), full_dir, env);
    expect_rendered(full, full_dir / "f.png");
    EXPECT_NE(full.out.find("budget 0: the full configuration (no probe)"), std::string::npos) << full.out;
    EXPECT_EQ(full.err.find("probe error"), std::string::npos) << full.err;
    EXPECT_NE(full.out.find("8 SRBF lights"), std::string::npos) << full.out;
    fs::remove_all(cache);
}

// Method table (Ren et al. 2010's convolution table) renders, close to xu's image (the table is built
// from xu's closed form; tests/bench/conv_table_study.cpp measures how close).
// A frame whose lights take several shading passes (a 4K frame of 128 lights took 13.5 minutes on llvmpipe) shows
// its progress by passes; one that fits in one pass says nothing.
TEST(RenderCli, AFrameOfManyPassesShowsItsProgress) {
    fs::path dir = fresh_dir("progress");
    // at budget 0: the scene's budget may choose fewer lights (it chose 16 of the 64 since the shadows' calibration)
    CliRun many = run_render("--set lights.count=64 --budget 0 --out " + (dir / "many.png").string(), dir);
    ASSERT_EQ(many.code, 0) << many.err;
    EXPECT_NE(many.err.find("shading: lights"), std::string::npos) << many.err;
    EXPECT_NE(many.err.find("100%"), std::string::npos) << many.err;
    CliRun few = run_render("--set lights.count=2 --out " + (dir / "few.png").string(), dir);
    ASSERT_EQ(few.code, 0) << few.err;
    EXPECT_EQ(few.err.find("shading: lights"), std::string::npos) << few.err;
}

// Both at the full configuration (budget 0): under the default scene's error budget both may be given the same
// cheaper configuration (the small scene's probe chose the table for --method xu too, 4.86% against 5%).
TEST(RenderCli, TableMethodRendersNearXu) {
    const fs::path dir = fresh_dir("table");
    const fs::path table = dir / "table.exr";
    CliRun r = run_render("--method table --budget 0 --set render.background=false --out " + table.string(), dir);
    expect_rendered(r, table);
    EXPECT_NE(r.out.find("table, "), std::string::npos) << r.out;
    const fs::path xu_dir = fresh_dir("table_xu");
    const fs::path xu = xu_dir / "xu.exr";
    expect_rendered(run_render("--method xu --budget 0 --set render.background=false --out " + xu.string(), xu_dir),
                    xu);
    RelativeDifference d = relative_difference(read_image(table.string()), read_image(xu.string()));
    EXPECT_GT(d.l1, 0.0);
    EXPECT_LT(d.l1, 0.1);
}

TEST(RenderCli, WritesATinyLinearExr) {
    const fs::path dir = fresh_dir("exr");
    const fs::path file = dir / "x.exr";
    CliRun r = run_render("--out " + file.string(), dir);
    expect_rendered(r, file);
    Image img = read_image(file.string());
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 48);
    ASSERT_GE(img.channels, 3);
    size_t off_8bit_grid = 0; // linear float: values that are no multiple of 1/255
    for (float v : img.pixels) {
        ASSERT_TRUE(std::isfinite(v) && v >= 0.0f) << v;
        if (std::abs(v * 255.0f - std::round(v * 255.0f)) > 1e-3f) ++off_8bit_grid;
    }
    EXPECT_GT(off_8bit_grid, img.pixels.size() / 2) << "the EXR looks 8-bit quantised, not linear float";
}

// The summary's frame line: GPU time per pass where the driver's timer queries are real, else the wall
// time and why (llvmpipe's queries once gave "GPU 977725.7 ms" for a 43 s render).
TEST(RenderCli, SummaryNamesWallTimeWhereTheGpuTimeIsNotReal) {
    const fs::path dir = fresh_dir("timing");
    const fs::path file = dir / "x.exr";
    CliRun r = run_render("--out " + file.string(), dir);
    expect_rendered(r, file);
    const std::string first_line = r.out.substr(0, r.out.find('\n')); // "... 4x MSAA; egl-device, llvmpipe (...)"
    const size_t renderer_at = first_line.find(", ", first_line.rfind("; "));
    ASSERT_NE(renderer_at, std::string::npos) << first_line;
    const std::string renderer = first_line.substr(renderer_at + 2);
    if (software_gl(renderer)) {
        EXPECT_NE(r.out.find("frame: wall "), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("no GPU time: a software rasteriser's timer queries do not measure it"), std::string::npos)
            << r.out;
        EXPECT_EQ(r.out.find("frame: GPU"), std::string::npos) << "a GPU time from " << renderer << ":\n" << r.out;
    } else {
        EXPECT_TRUE(r.out.find("frame: GPU ") != std::string::npos || r.out.find("frame: wall ") != std::string::npos)
            << r.out;
    }
}

struct BadCase {
    const char* name;    // the case's output folder
    std::string args;    // after the small scene; OUT stands for the case's output folder
    const char* message; // a key phrase stderr must contain
    std::string env = "";
};

std::string with_out_dir(std::string args, const fs::path& dir) {
    for (size_t at; (at = args.find("OUT")) != std::string::npos;) args.replace(at, 3, dir.string());
    return args;
}

TEST(RenderCli, BadInputNamesTheProblemExitsTwoAndWritesNothing) {
    const fs::path scenes = fresh_dir("scenes");
    std::ofstream(scenes / "broken.json") << "{\"hair\": ";
    std::ofstream(scenes / "unknown_key.json") << R"({"hair": {"procedural": {"strands": 300}}, "colour": 1})";
    const std::string broken = (scenes / "broken.json").string(), unknown = (scenes / "unknown_key.json").string();
    std::ofstream(scenes / "flat.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n"; // vertices, no faces
    std::ofstream(scenes / "nan.obj") << "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const std::string flat_obj = (scenes / "flat.obj").string(), nan_obj = (scenes / "nan.obj").string();

    const BadCase cases[] = {
        {"missing_scene", "--scene " + (scenes / "missing.json").string() + " --out OUT/x.png",
         "cannot open scene file"},
        {"invalid_json", "--scene " + broken + " --out OUT/x.png", "not valid JSON"},
        {"unknown_scene_key", "--scene " + unknown + " --out OUT/x.png", "unknown key 'scene.colour'"},
        {"unknown_param", "--set nosuchparam=1 --out OUT/x.png", "unknown parameter 'nosuchparam'"},
        {"param_out_of_range", "--set eta=7 --out OUT/x.png", "'eta' = 7"},
        {"param_not_a_number", "--set eta=abc --out OUT/x.png", "params.eta: expected a number (got \"abc\")"},
        {"render_key_out_of_range", "--set render.samples=40 --out OUT/x.png",
         "render.samples must be 1 .. 32 (got 40)"},
        {"unknown_render_key", "--set render.nosuch=1 --out OUT/x.png", "unknown key 'nosuch'"},
        {"jpeg_output", "--out OUT/x.jpg", ".png or .exr"},
        {"missing_out_dir", "--out OUT/missing/x.png", "does not exist"},
        {"unknown_backend", "--backend vulkan --out OUT/x.png", "vulkan"},
        {"missing_environment_map", "--env /nowhere/map.exr --out OUT/x.png", "/nowhere/map.exr"},
        {"non_2_to_1_environment_map",
         "--env " + std::string(HAIRSHADE_SOURCE_DIR) + "/tests/golden/head_default.png --out OUT/x.png",
         "twice as wide"},
        // kSmallScene sets hair.procedural keys, which a hair file does not take
        {"hair_file_and_procedural_keys", "--hair some.hair --out OUT/x.png", "hair.file or hair.procedural, not both"},
        {"zero_lights", "--lights 0 --out OUT/x.png", "--lights"},
        {"missing_head_file", "--set head.file=/nowhere/head.obj --out OUT/x.png",
         "cannot open head file /nowhere/head.obj"},
        {"head_without_triangles", "--set head.file=" + flat_obj + " --out OUT/x.png", "has no triangles"},
        {"head_nan_vertex", "--set head.file=" + nan_obj + " --out OUT/x.png", "not finite"},
        {"head_enabled_not_bool", "--set head.enabled=1 --out OUT/x.png", "head.enabled must be true or false"},
        {"unknown_head_key", "--set head.colour=1 --out OUT/x.png", "unknown key 'colour'"},
        {"lobe_samples_out_of_range", "--set shadows.lobe_samples=7 --out OUT/x.png",
         "shadows.lobe_samples must be 1 .. 6 (got 7)"},
        {"zero_width", "--width 0 --out OUT/x.png", "--width"},
        {"unknown_method", "--method ren --out OUT/x.png", "--method"},
        {"unknown_method_key", "--set render.method=ren --out OUT/x.png", "ren"},
        // --budget E is render.error_budget: a relative L1 in [0, 1]
        {"negative_budget", "--budget=-0.1 --out OUT/x.png", "render.error_budget must be"},
        {"budget_over_one", "--budget 1.5 --out OUT/x.png", "render.error_budget must be"},
        {"nan_budget", "--budget nan --out OUT/x.png", "render.error_budget"},
        {"text_budget", "--budget lots --out OUT/x.png", "render.error_budget"},
        // Mesa then reports 3.3 for every context it makes, so EGL and OSMesa both fail the 4.3 core check
        {"no_gl43_context", "--out OUT/x.png", "no usable OpenGL 4.3 context", "MESA_GL_VERSION_OVERRIDE=3.3"},
        // the forward path's reference method sums passes over the pre-pass depth (the deferred path has its own)
        {"reference_without_prepass",
         "--method reference --set render.shading_path=forward --set render.depth_prepass=false --out OUT/x.png",
         "needs the depth pre-pass"},
    };
    for (const BadCase& c : cases) {
        SCOPED_TRACE(c.name);
        const fs::path dir = fresh_dir(c.name);
        CliRun r = run_render(with_out_dir(c.args, dir), dir, c.env);
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected \"" << c.message << "\" in: " << r.err;
        EXPECT_TRUE(entries_of(dir).empty()) << "left in the output folder: " << joined(entries_of(dir));
    }
}

// --backend glfw renders in a hidden window (a display is needed: Xvfb here) and gives the EGL image.
TEST(RenderCli, GlfwHiddenWindowUnderXvfbMatchesEgl) {
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("glfw_vs_egl");
    CliRun egl = run_render("--backend egl --out " + (dir / "egl.exr").string(), dir);
    ASSERT_EQ(egl.code, 0) << egl.err;
    CliRun glfw = run_render("--backend glfw --out " + (dir / "glfw.exr").string(), dir, "xvfb-run -a");
    ASSERT_EQ(glfw.code, 0) << glfw.err;
    EXPECT_NE(glfw.out.find("glfw"), std::string::npos) << glfw.out;
    Image a = read_image((dir / "egl.exr").string()), b = read_image((dir / "glfw.exr").string());
    ImageComparison c = compare_images(b, a, 1e-5f, 0.0);
    EXPECT_TRUE(c.matches) << c.message;
}

// --help says what the option tables say: the choices and ranges come from the render keys' table.
TEST(RenderCli, HelpComesFromTheSpecs) {
    const fs::path dir = fresh_dir("help");
    CliRun r = run_hairshade("render --help", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string& h = r.out;
    EXPECT_NE(h.find("{xu,reference,table,directional,kajiya-kay,pathtrace}"), std::string::npos) << h;
    EXPECT_NE(h.find("one of xu, reference, table, directional, kajiya-kay (render.method"), std::string::npos) << h;
    EXPECT_NE(h.find("image width in pixels, 1 .. 16384 (render.width"), std::string::npos) << h;
    EXPECT_NE(h.find("image height in pixels, 1 .. 16384 (render.height"), std::string::npos) << h;
    EXPECT_NE(h.find("`hairshade settings`"), std::string::npos) << "--set points at the keys' listing: " << h;
    // --env takes a map as well as a lights file, and --lights sizes the fit
    EXPECT_NE(h.find(".exr or .hdr"), std::string::npos) << h;
    EXPECT_NE(h.find("fitted to the scene's environment map"), std::string::npos) << h;
    EXPECT_EQ(h.find("lights file (JSON list"), std::string::npos) << "the old --env text: " << h;

    CliRun edit = run_hairshade("edit --help", dir);
    ASSERT_EQ(edit.code, 0) << edit.err;
    EXPECT_NE(edit.out.find("`hairshade settings`"), std::string::npos) << edit.out;
    EXPECT_NE(edit.out.find("64x48 .. 8192x8192"), std::string::npos) << edit.out;
    CliRun fit = run_hairshade("fit-env --help", dir);
    ASSERT_EQ(fit.code, 0) << fit.err;
    EXPECT_NE(fit.out.find("lights.repair"), std::string::npos) << fit.out;
}

// `hairshade settings` lists every render, camera and shadows key with its type, default and valid values.
template <class S>
void expect_listed(const std::string& listing, const char* section, const std::vector<SettingSpec<S>>& specs) {
    const S defaults{};
    for (const SettingSpec<S>& s : specs) {
        const std::string key = std::string(section) + "." + s.key;
        size_t at = listing.find("\n" + key + " ");
        ASSERT_NE(at, std::string::npos) << key << " is not listed";
        const std::string line = listing.substr(at + 1, listing.find('\n', at + 1) - at - 1);
        EXPECT_NE(line.find(std::string(" ") + setting_type_name(s) + " "), std::string::npos) << line;
        EXPECT_NE(line.find(" " + setting_value_text(s, defaults) + " "), std::string::npos) << line;
        EXPECT_NE(line.find(s.meaning), std::string::npos) << line;
        if (std::holds_alternative<int S::*>(s.field) || std::holds_alternative<float S::*>(s.field)) {
            EXPECT_NE(line.find(s.range.text(s.unit)), std::string::npos) << line;
        }
    }
}

TEST(RenderCli, SettingsListsEveryKeyWithItsDefaultAndRange) {
    const fs::path dir = fresh_dir("settings");
    CliRun r = run_hairshade("settings", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    expect_listed(r.out, "render", render_settings_spec());
    expect_listed(r.out, "render", budget_settings_spec()); // render.error_budget
    expect_listed(r.out, "camera", camera_settings_spec());
    expect_listed(r.out, "shadows", shadow_settings_spec());
    EXPECT_NE(r.out.find("render.samples               int    4         1 .. 32"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("0 (auto) or 8 .. 512"), std::string::npos) << r.out;
}

// Without a display, --backend glfw says so and exits 2.
TEST(RenderCli, GlfwWithoutADisplayExitsTwo) {
    const fs::path dir = fresh_dir("glfw_no_display");
    CliRun r = run_render("--backend glfw --out " + (dir / "x.png").string(), dir, "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("display"), std::string::npos) << r.err;
    EXPECT_TRUE(entries_of(dir).empty());
}

} // namespace
} // namespace hairshade
