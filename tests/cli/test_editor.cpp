// `hairshade edit --script` in a real window under Xvfb: edits change the pixels they should and no others,
// undo restores the image exactly, the window shows the frame; bad scripts, files and no display exit 2.
// And the two HairRenderer methods painting needs, headless: picking strands, modifiers in place.
#include <gtest/gtest.h>

#include "cli_run.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "gpu/gl_context.h"
#include "hair/procedural.h"
#include "image/image.h"
#include "render/camera.h"
#include "srbf/srbf_lights.h"
#include "render/hair_renderer.h"

namespace hairshade {
namespace {

using namespace cli_test;

// A sheet of parallel vertical strands filling the middle of the view, three studio lights, one shade a
// pixel: a 128x96 frame takes tens of milliseconds on llvmpipe. Its corners are background.
const char* kSheetScene = R"({
  "hair": {"procedural": {"style": "sheet", "strands": 500, "segments": 8, "radius": 0.02, "seed": 1}},
  "lights": {"preset": "studio", "count": 3},
  "camera": {"yaw_deg": 0, "pitch_deg": 0, "fov_deg": 30},
  "render": {"samples": 4, "max_shades": 1, "reference_directions": 96}
})";

bool have_xvfb() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

fs::path fresh_dir(const std::string& name) { return cli_test::fresh_dir("editor", name); }

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

// Runs `hairshade edit <args>` under xvfb-run. The status is the editor's own, written by the shell inside
// (xvfb-run's exit status can report its own clean-up trouble instead). Each test process looks for a free
// X server number from its own start, and a server that did not start is tried once more, so that tests
// run in parallel do not collide.
CliRun run_editor(const std::string& args, const fs::path& dir, bool with_display = true) {
    const fs::path log = dir.parent_path() / (dir.filename().string() + ".log");
    const std::string out = log.string() + ".out", err = log.string() + ".err", rc = log.string() + ".rc";
    const std::string inner =
        std::string(HAIRSHADE_BIN) + " edit " + args + " > " + out + " 2> " + err + "; echo $? > " + rc;
    const std::string server = std::to_string(100 + (::getpid() % 400) * 5);
    const std::string cmd = with_display ? "xvfb-run -a -n " + server + " sh -c '" + inner + "' 2> /dev/null"
                                         : "env -u DISPLAY -u WAYLAND_DISPLAY sh -c '" + inner + "'";
    std::string code;
    for (int attempt = 0; attempt < 2 && code.empty(); ++attempt) {
        fs::remove(rc);
        std::system(cmd.c_str());
        code = slurp(rc);
    }
    CliRun r;
    r.code = code.empty() ? -1 : std::atoi(code.c_str());
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

// The sheet with 32 segments a strand (about 3 pixels each at 128x96), for painting along the strands.
std::string fine_sheet_scene() {
    std::string s = kSheetScene;
    const std::string eight = "\"segments\": 8";
    return s.replace(s.find(eight), eight.size(), "\"segments\": 32");
}

// The sheet scene and `script` in `dir`, a window of `size` with the hair at the viewport's full resolution.
CliRun run_script(const fs::path& dir, const std::string& script, const std::string& size = "128x96",
                  const std::string& scene = kSheetScene) {
    write_text(dir / "scene.json", scene);
    write_text(dir / "script.json", script);
    return run_editor("--scene " + (dir / "scene.json").string() + " --script " + (dir / "script.json").string() +
                          " --size " + size + " --viewport-scale 1",
                      dir);
}

Image load(const fs::path& file) {
    EXPECT_TRUE(fs::exists(file)) << file;
    return fs::exists(file) ? read_image(file.string()) : Image();
}

// Pixels of a and b that differ in any channel, within the box [x0, x1) x [y0, y1).
size_t differing(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
    size_t n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c)
                if (a.at(x, y, c) != b.at(x, y, c)) {
                    ++n;
                    break;
                }
    return n;
}

size_t differing(const Image& a, const Image& b) { return differing(a, b, 0, 0, a.width, a.height); }

bool identical(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.channels == b.channels && a.pixels == b.pixels;
}

TEST(Editor, EditsChangeTheHairUndoRestoresItExactly) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("edits");
    CliRun r = run_script(dir, R"([
      {"panel": false},
      {"screenshot": "base.png"},
      {"set": "sigma_a=3,3,0.2"},
      {"screenshot": "sigma.png"},
      {"undo": 1},
      {"screenshot": "undone.png"},
      {"redo": 1},
      {"screenshot": "redone.png"},
      {"undo": 1},
      {"lobe": "TT", "on": false},
      {"screenshot": "no_tt.png"},
      {"lobe": "TT", "on": true},
      {"screenshot": "tt_again.png"},
      {"report": "after edits"}
    ])");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("report after edits: frame"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("500 strands"), std::string::npos) << r.out;
    // the status line names its clock: GPU time only where the timer queries are real (never llvmpipe's)
    const bool gpu_timed = r.out.find("gpu_timed=1") != std::string::npos;
    EXPECT_NE(r.out.find(gpu_timed ? " ms (GPU time) |" : " ms (wall time) |"), std::string::npos) << r.out;
    Image base = load(dir / "base.png"), sigma = load(dir / "sigma.png"), undone = load(dir / "undone.png");
    Image redone = load(dir / "redone.png"), no_tt = load(dir / "no_tt.png"), tt_again = load(dir / "tt_again.png");
    ASSERT_EQ(base.width, 128);
    ASSERT_EQ(base.height, 96);
    // the sheet fills the middle: a sigma_a edit changes most of it, and none of the background corners
    EXPECT_GT(differing(base, sigma, 40, 30, 88, 66), size_t(0.9 * 48 * 36));
    EXPECT_EQ(differing(base, sigma, 0, 0, 12, 12), 0u) << "a parameter edit changed the background (top left)";
    EXPECT_EQ(differing(base, sigma, 116, 84, 128, 96), 0u) << "a parameter edit changed the background (bottom right)";
    EXPECT_TRUE(identical(base, undone)) << differing(base, undone) << " pixels differ after undo";
    EXPECT_TRUE(identical(sigma, redone)) << differing(sigma, redone) << " pixels differ after redo";
    EXPECT_GT(differing(base, no_tt, 40, 30, 88, 66), size_t(0.5 * 48 * 36)) << "switching TT off changed too little";
    EXPECT_TRUE(identical(base, tt_again)) << "TT back on is not the image with TT";
}

// xu.variant switches the shading (the seed's image differs from the improved one's) and comes back bit for bit;
// a render.* edit keeps the xu and shading keys (the editor rebuilt its render settings from render alone).
TEST(Editor, XuVariantSwitchesAndARenderEditKeepsIt) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("variant");
    CliRun r = run_script(dir, R"([
      {"panel": false},
      {"screenshot": "improved.png"},
      {"set": "xu.variant=seed"},
      {"screenshot": "seed.png"},
      {"set": "render.max_shades=1"},
      {"screenshot": "seed_again.png"},
      {"set": "xu.variant=improved"},
      {"screenshot": "improved_again.png"}
    ])");
    ASSERT_EQ(r.code, 0) << r.err;
    Image improved = load(dir / "improved.png"), seed = load(dir / "seed.png");
    Image seed_again = load(dir / "seed_again.png"), improved_again = load(dir / "improved_again.png");
    EXPECT_GT(differing(improved, seed), size_t(50));
    EXPECT_TRUE(identical(seed, seed_again)) << "the render edit reset xu.variant";
    EXPECT_TRUE(identical(improved, improved_again));
}

// The error budget in the editor (the script's form of the Rendering section's control): a choice for the view
// as it is, applied and printed; budget 0 gives the configuration back, the image as before bit for bit.
TEST(Editor, ErrorBudgetChoosesAppliesAndGivesBack) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("budget");
    CliRun r = run_script(dir, R"([
      {"panel": false},
      {"screenshot": "full.png"},
      {"budget": 0.2},
      {"screenshot": "budget.png"},
      {"budget": 0},
      {"screenshot": "back.png"}
    ])");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("script: budget 20.0%: probe error "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("chose the full configuration"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("script: budget 0: the full configuration"), std::string::npos) << r.out;
    Image full = load(dir / "full.png"), budget = load(dir / "budget.png"), back = load(dir / "back.png");
    EXPECT_FALSE(identical(full, budget)) << "the choice changed nothing";
    EXPECT_TRUE(identical(full, back)) << "budget 0 did not give the configuration back";
}

// The scene's render.error_budget: applied when the window opens the scene, before the script's first action,
// as the Rendering section's control chooses for the same view (the same image, bit for bit); --set
// render.error_budget=0 opens the full configuration; a budget out of range is refused before the window opens.
TEST(Editor, TheScenesErrorBudgetIsAppliedWhenItOpens) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    // the panel shown (390 pixels) beside a 128 x 96 viewport, in every run
    const std::string size = "518x96";
    std::string with_budget = kSheetScene;
    const std::string render = "\"render\": {";
    with_budget.insert(with_budget.find(render) + render.size(), "\"error_budget\": 0.2, ");

    const fs::path opened_dir = fresh_dir("budget_on_open");
    CliRun opened = run_script(opened_dir, R"([{"screenshot": "opened.png"}])", size, with_budget);
    ASSERT_EQ(opened.code, 0) << opened.err;
    EXPECT_NE(opened.err.find("hairshade edit: budget 20.0%: probe error "), std::string::npos) << opened.err;
    EXPECT_EQ(opened.err.find("chose the full configuration"), std::string::npos) << opened.err;

    const fs::path action_dir = fresh_dir("budget_by_action");
    CliRun chosen = run_script(action_dir, R"([{"budget": 0.2}, {"screenshot": "chosen.png"}, {"budget": 0},
                                              {"screenshot": "full.png"}])",
                               size);
    ASSERT_EQ(chosen.code, 0) << chosen.err;
    Image on_open = load(opened_dir / "opened.png"), by_action = load(action_dir / "chosen.png"),
          full = load(action_dir / "full.png");
    ASSERT_EQ(on_open.width, 128);
    EXPECT_TRUE(identical(on_open, by_action)) << "the budget on open chose otherwise than the control";
    EXPECT_FALSE(identical(on_open, full)) << "the budget on open changed nothing";

    // --set render.error_budget=0: no probe, the full configuration
    const fs::path zero_dir = fresh_dir("budget_zero");
    write_text(zero_dir / "scene.json", with_budget);
    write_text(zero_dir / "script.json", R"([{"screenshot": "zero.png"}])");
    const std::string files =
        "--scene " + (zero_dir / "scene.json").string() + " --script " + (zero_dir / "script.json").string();
    CliRun zero = run_editor(files + " --size " + size + " --viewport-scale 1 --set render.error_budget=0", zero_dir);
    ASSERT_EQ(zero.code, 0) << zero.err;
    EXPECT_EQ(zero.err.find("probe error"), std::string::npos) << zero.err;
    EXPECT_TRUE(identical(load(zero_dir / "zero.png"), full)) << "budget 0 did not open the full configuration";

    CliRun bad = run_editor(files + " --size " + size + " --set render.error_budget=2", zero_dir);
    EXPECT_EQ(bad.code, 2) << bad.err;
    EXPECT_NE(bad.err.find("render.error_budget must"), std::string::npos) << bad.err;
}

TEST(Editor, PaintChangesTheStrandsUnderTheBrushOnly) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("paint");
    // a vertical stroke down the middle of the vertical strands, radius 5 px
    CliRun r = run_script(dir, R"([
      {"panel": false},
      {"screenshot": "base.png"},
      {"paint": [[64, 30], [64, 60]], "radius": 5, "sigma_a_scale": [6, 6, 6]},
      {"screenshot": "dark.png"},
      {"undo": 1},
      {"screenshot": "undone.png"},
      {"paint": [[64, 40]], "radius": 5, "beta_R_scale": 3},
      {"screenshot": "wide.png"}
    ])");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("painted "), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("painted 0 points"), std::string::npos) << r.out;
    Image base = load(dir / "base.png"), dark = load(dir / "dark.png"), undone = load(dir / "undone.png"),
          wide = load(dir / "wide.png");
    ASSERT_EQ(base.width, 128);
    // under the brush every pixel changed, and strands 20 px to either side are untouched
    EXPECT_EQ(differing(base, dark, 62, 32, 67, 58), size_t(5 * 26)) << "pixels under the brush kept their colour";
    EXPECT_EQ(differing(base, dark, 0, 0, 44, 96), 0u) << "pixels far left of the stroke changed";
    EXPECT_EQ(differing(base, dark, 84, 0, 128, 96), 0u) << "pixels far right of the stroke changed";
    // painting sigma_a up darkens (the white R highlight, which sigma_a does not touch, stays)
    double before = 0.0, after = 0.0;
    for (int y = 32; y < 58; ++y)
        for (int x = 62; x < 67; ++x)
            for (int c = 0; c < 3; ++c) before += base.at(x, y, c), after += dark.at(x, y, c);
    EXPECT_LT(after, 0.95 * before);
    EXPECT_TRUE(identical(base, undone)) << differing(base, undone) << " pixels differ after undoing the stroke";
    // highlight width alone
    EXPECT_GT(differing(base, wide, 62, 32, 67, 58), 0u);
    EXPECT_EQ(differing(base, wide, 0, 0, 44, 96), 0u);
}

// Painting is per point: a stroke across the middle of the sheet's strands changes them under the brush and
// not their roots or tips; erase restores the image bit for bit, the root-to-tip mask paints only the tips, a
// preset carries the paint (its paint file beside it), and `render` with that file (hair.paint) gives the
// editor's image.
TEST(Editor, PaintAlongTheStrandEraseMaskAndPresets) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("paint_along");
    CliRun r = run_script(dir, R"([
      {"panel": false},
      {"screenshot": "base.png"},
      {"paint": [[64, 40], [64, 56]], "radius": 6, "sigma_a_scale": [6, 6, 6], "falloff": 0},
      {"screenshot": "dark.png"},
      {"save_preset": "painted.json"},
      {"paint": [[64, 40], [64, 56]], "radius": 10, "erase": true, "falloff": 0},
      {"screenshot": "erased.png"},
      {"undo": 2},
      {"screenshot": "undone.png"},
      {"load_preset": "painted.json"},
      {"screenshot": "loaded.png"},
      {"undo": 1},
      {"paint": [[64, 6], [64, 90]], "radius": 4, "sigma_a_scale": [6, 6, 6], "falloff": 0, "mask": [0.6, 1]},
      {"screenshot": "tips.png"},
      {"report": "after the tips"}
    ])",
                          "128x96", fine_sheet_scene());
    ASSERT_EQ(r.code, 0) << r.err;
    Image base = load(dir / "base.png"), dark = load(dir / "dark.png"), erased = load(dir / "erased.png");
    Image undone = load(dir / "undone.png"), loaded = load(dir / "loaded.png"), tips = load(dir / "tips.png");
    ASSERT_EQ(base.width, 128);
    ASSERT_EQ(base.height, 96);
    // under the brush every pixel changed; along the same strands (the same columns) above and below it, by
    // more than the brush and a segment (3 px), none did; nor far to the sides
    EXPECT_EQ(differing(base, dark, 62, 42, 67, 55), size_t(5 * 13)) << "pixels under the brush kept their colour";
    EXPECT_EQ(differing(base, dark, 56, 0, 73, 28), 0u)
        << "the same strands changed above the brush (toward the roots)";
    EXPECT_EQ(differing(base, dark, 56, 68, 73, 96), 0u)
        << "the same strands changed below the brush (toward the tips)";
    EXPECT_EQ(differing(base, dark, 0, 0, 48, 96), 0u);
    EXPECT_EQ(differing(base, dark, 80, 0, 128, 96), 0u);
    double before = 0.0, after = 0.0;
    for (int y = 42; y < 55; ++y)
        for (int x = 62; x < 67; ++x)
            for (int c = 0; c < 3; ++c) before += base.at(x, y, c), after += dark.at(x, y, c);
    EXPECT_LT(after, 0.95 * before) << "sigma_a x 6 darkens";
    EXPECT_TRUE(identical(base, erased)) << differing(base, erased) << " pixels differ after erasing the stroke";
    EXPECT_TRUE(identical(base, undone)) << differing(base, undone) << " pixels differ after undoing both strokes";
    EXPECT_TRUE(identical(dark, loaded)) << differing(dark, loaded)
                                         << " pixels differ after loading the painted preset";
    EXPECT_TRUE(fs::exists(dir / "painted.paint")) << "no paint file beside the preset";
    EXPECT_NE(slurp(dir / "painted.json").find("\"paint\": \"painted.paint\""), std::string::npos)
        << slurp(dir / "painted.json");
    EXPECT_NE(slurp(dir / "painted.json").find("\"eumelanin\""), std::string::npos) << "the preset stores melanin";
    // the mask: a stroke down the whole strand paints its tip part only (root 0 .. 0.6 is the top 60%)
    EXPECT_EQ(differing(base, tips, 56, 0, 73, 52), 0u) << "the mask let the stroke paint toward the roots";
    EXPECT_GT(differing(base, tips, 62, 64, 67, 90), size_t(0.9 * 5 * 26)) << "the tips were not painted";
    // render with the preset's paint file gives the editor's painted frame
    const fs::path rendered = dir / "rendered.png";
    CliRun rr = run_hairshade("render --scene " + (dir / "scene.json").string() +
                                  " --set hair.paint=" + (dir / "painted.paint").string() +
                                  " --width 128 --height 96 --quiet --out " + rendered.string(),
                              dir);
    ASSERT_EQ(rr.code, 0) << rr.err;
    Image from_render = load(rendered);
    ASSERT_EQ(from_render.width, 128);
    EXPECT_EQ(differing(base, from_render, 62, 42, 67, 55), size_t(5 * 13)) << "render did not show the paint";
    EXPECT_TRUE(identical(dark, from_render)) << differing(dark, from_render) << " pixels differ from the editor's";
}

TEST(Editor, PresetsRoundTripAndTheWindowShowsTheFrame) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("presets_window");
    // a 520x320 window: the panel on the left 390 pixels, the 130x320 viewport right of it, the status line
    // over the viewport's bottom 26 rows
    constexpr int kPanel = 390, kWidth = 520, kHeight = 320, kAboveStatus = kHeight - 26;
    CliRun r = run_script(dir, R"([
      {"screenshot": "base.png"},
      {"window_screenshot": "window_base.png"},
      {"save_preset": "preset.json"},
      {"set": "beta_R_deg=14"},
      {"set": "eta=1.7"},
      {"window_screenshot": "window_edited.png"},
      {"screenshot": "edited.png"},
      {"load_preset": "preset.json"},
      {"screenshot": "loaded.png"},
      {"save_preset": "preset_again.json"},
      {"undo": 1},
      {"screenshot": "before_load.png"}
    ])",
                          std::to_string(kWidth) + "x" + std::to_string(kHeight));
    ASSERT_EQ(r.code, 0) << r.err;
    Image base = load(dir / "base.png"), edited = load(dir / "edited.png"), loaded = load(dir / "loaded.png");
    Image before_load = load(dir / "before_load.png");
    Image window = load(dir / "window_base.png"), window_edited = load(dir / "window_edited.png");
    ASSERT_EQ(base.width, kWidth - kPanel);
    ASSERT_EQ(base.height, kHeight);
    ASSERT_EQ(window.width, kWidth);
    ASSERT_EQ(window.height, kHeight);
    EXPECT_GT(differing(base, edited), 1000u);
    EXPECT_TRUE(identical(base, loaded)) << "loading the saved preset did not give the saved image back";
    EXPECT_TRUE(identical(edited, before_load)) << "undoing the preset load did not give the edited image back";
    EXPECT_EQ(slurp(dir / "preset.json"), slurp(dir / "preset_again.json")) << "the same preset saved twice differs";
    EXPECT_NE(slurp(dir / "preset.json").find("\"eta\": 1.55"), std::string::npos) << slurp(dir / "preset.json");
    size_t temporaries = 0; // none left beside the presets
    for (const auto& e : fs::directory_iterator(dir))
        temporaries += e.path().filename().string().find(".tmp") != std::string::npos;
    EXPECT_EQ(temporaries, 0u);
    // the window: its viewport shows exactly the offscreen frame (above the status line), the panel is drawn
    // left of it, and an edit shows in the very next window frame
    size_t base_vs_window = 0, edited_vs_window = 0;
    for (int y = 0; y < kAboveStatus; ++y)
        for (int x = 0; x < kWidth - kPanel; ++x)
            for (int c = 0; c < 3; ++c) {
                base_vs_window += window.at(kPanel + x, y, c) != base.at(x, y, c);
                edited_vs_window += window_edited.at(kPanel + x, y, c) != edited.at(x, y, c);
            }
    EXPECT_EQ(base_vs_window, 0u) << "the window's viewport is not the rendered frame";
    EXPECT_EQ(edited_vs_window, 0u) << "the window after the edit is not the edited frame";
    size_t panel_pixels_unlike_grey = 0;
    for (int y = 40; y < kAboveStatus; ++y)
        for (int x = 10; x < kPanel - 10; ++x)
            panel_pixels_unlike_grey += std::abs(window.at(x, y, 0) - window.at(x, y, 2)) > 0.05f;
    EXPECT_GT(panel_pixels_unlike_grey, 1000u) << "no panel drawn (its blue frames and sliders)";
}

TEST(Editor, ErrorViewAndReferenceMethodRender) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("error_view");
    CliRun r = run_script(dir, R"([
      {"panel": false},
      {"screenshot": "xu.png"},
      {"view": "error"},
      {"screenshot": "error.png"},
      {"view": "R"},
      {"screenshot": "r_only.png"},
      {"view": "multiple scattering"},
      {"screenshot": "ms_only.png"},
      {"method": "kajiya-kay"},
      {"view": "error"},
      {"screenshot": "error_kajiya_kay.png"},
      {"view": "shaded"},
      {"method": "reference"},
      {"screenshot": "reference.png"},
      {"report": "reference"}
    ])");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("| reference"), std::string::npos) << r.out;
    Image xu = load(dir / "xu.png"), error = load(dir / "error.png"), r_only = load(dir / "r_only.png"),
          reference = load(dir / "reference.png");
    ASSERT_EQ(error.width, 128);
    // the error view: dark grey where there is no hair (a corner), colours of the ramp over the sheet
    EXPECT_NEAR(error.at(2, 2, 0), 0.12f, 0.01f);
    EXPECT_NEAR(error.at(2, 2, 1), 0.12f, 0.01f);
    size_t coloured = 0;
    for (int y = 30; y < 66; ++y)
        for (int x = 40; x < 88; ++x)
            coloured += std::abs(error.at(x, y, 0) - error.at(x, y, 2)) > 0.2f || error.at(x, y, 1) > 0.5f;
    EXPECT_GT(coloured, size_t(0.9 * 48 * 36));
    EXPECT_GT(differing(xu, r_only, 40, 30, 88, 66), 1000u);
    // the multiple-scattering view: the dual-scattering term alone, dimmer than the shaded hair, the same background
    Image ms_only = load(dir / "ms_only.png");
    EXPECT_GT(differing(xu, ms_only, 40, 30, 88, 66), 1000u);
    EXPECT_EQ(differing(xu, ms_only, 0, 0, 12, 12), 0u);
    double sum_xu = 0.0, sum_ms = 0.0;
    for (int y = 30; y < 66; ++y)
        for (int x = 40; x < 88; ++x) sum_xu += xu.at(x, y, 1), sum_ms += ms_only.at(x, y, 1);
    EXPECT_LT(sum_ms, sum_xu);
    EXPECT_GT(sum_ms, 0.0);
    // the error view compares the method shown: Kajiya-Kay's errors are not xu's (the same hair, the same grey
    // where there is none)
    Image error_kk = load(dir / "error_kajiya_kay.png");
    EXPECT_GT(differing(error, error_kk, 40, 30, 88, 66), 500u);
    EXPECT_EQ(differing(error, error_kk, 0, 0, 12, 12), 0u);
    // the reference sees the same hair: same background, different shading
    EXPECT_EQ(differing(xu, reference, 0, 0, 12, 12), 0u);
    EXPECT_GT(differing(xu, reference, 40, 30, 88, 66), 100u);
}

// A figure `key=value` of a report line labelled `label` (NaN when absent).
double report_figure(const std::string& out, const std::string& label, const std::string& key) {
    size_t line = out.find("report " + label + ": frame_ms=");
    if (line == std::string::npos) return std::nan("");
    size_t end = out.find('\n', line);
    size_t at = out.find(" " + key + "=", line);
    if (at == std::string::npos || at > end) return std::nan("");
    return std::atof(out.c_str() + at + key.size() + 2);
}

// An edit shows a first frame, then refines a step a UI frame (the panel drawn between steps) to the frame
// the offscreen one-shot renders; report gives both latencies; an exposure edit needs no refinement.
TEST(Editor, AnEditRefinesProgressivelyWithThePanelDrawnBetweenSteps) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("progressive");
    constexpr int kPanel = 390, kWidth = 520, kHeight = 320, kAboveStatus = kHeight - 26;
    CliRun r = run_script(dir, R"([
      {"refinement": {"items_per_step": 1, "bands": 4, "steps_per_frame": 1}},
      {"set": "eta=1.7"},
      {"report": "eta"},
      {"window_screenshot": "window.png"},
      {"viewport_scale": 0.5},
      {"screenshot": "one_shot.png"},
      {"exposure": 0.5},
      {"report": "exposure"},
      {"refinement": "auto"},
      {"set": "beta_R_deg=12"},
      {"report": "auto"}
    ])",
                          std::to_string(kWidth) + "x" + std::to_string(kHeight));
    ASSERT_EQ(r.code, 0) << r.err;
    double first = report_figure(r.out, "eta", "first_frame_ms"), refined = report_figure(r.out, "eta", "refined_ms");
    std::printf("[ editor   ] eta edit: first frame %.0f ms, refined %.0f ms, %g UI frames\n", first, refined,
                report_figure(r.out, "eta", "refine_frames"));
    EXPECT_GE(first, 0.0) << r.out;
    EXPECT_GE(refined, first) << r.out;
    // three lights one at a time over four bands: twelve steps, one a loop iteration (the events polled
    // between them, the window redrawn on input, on a new image or every 100 ms)
    EXPECT_GE(report_figure(r.out, "eta", "refine_frames"), 12.0) << r.out;
    // the longest UI frame after the first frame: one of the frames while refining, no longer than the longest
    double after_first = report_figure(r.out, "eta", "ui_frame_after_first_max_ms");
    EXPECT_GT(after_first, 0.0) << r.out;
    EXPECT_LE(after_first, report_figure(r.out, "eta", "ui_frame_max_ms")) << r.out;
    EXPECT_EQ(report_figure(r.out, "eta", "visibility_ran"), 0.0) << "a parameter edit ran the visibility pass";
    EXPECT_NE(r.out.find("edit -> first frame"), std::string::npos) << r.out;
    // the refined window frame is the one-shot frame, up to float summation order (one 8-bit step): the
    // screenshot at the viewport's size renders afresh, the viewport having gone to half its scale
    Image window = load(dir / "window.png"), one_shot = load(dir / "one_shot.png");
    ASSERT_EQ(one_shot.width, kWidth - kPanel);
    ASSERT_EQ(window.width, kWidth);
    size_t beyond_one_step = 0, hair = 0;
    for (int y = 0; y < kAboveStatus; ++y)
        for (int x = 0; x < kWidth - kPanel; ++x)
            for (int c = 0; c < 3; ++c) {
                beyond_one_step += std::abs(window.at(kPanel + x, y, c) - one_shot.at(x, y, c)) > 1.5f / 255.0f;
                hair += std::abs(one_shot.at(x, y, c) - one_shot.at(2, 2, c)) > 0.02f;
            }
    EXPECT_EQ(beyond_one_step, 0u) << "the refined frame is not the one-shot frame";
    EXPECT_GT(hair, 1000u);
    // an exposure edit runs the display pass alone: its first frame is its refined frame
    EXPECT_EQ(report_figure(r.out, "exposure", "first_frame_ms"), report_figure(r.out, "exposure", "refined_ms"))
        << r.out;
    EXPECT_GE(report_figure(r.out, "auto", "refined_ms"), 0.0) << r.out;
}

// Method table after a parameter edit: xu's coarse frame first, the convolution table built in parts over
// the next UI frames, then the table's frame, equal to a one-shot render of it.
TEST(Editor, ATableEditShowsXuFirstAndBuildsTheTableInParts) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("table_in_parts");
    constexpr int kPanel = 390, kWidth = 520, kHeight = 320, kAboveStatus = kHeight - 26;
    CliRun r = run_script(dir, R"([
      {"method": "table"},
      {"set": "eta=1.7"},
      {"report": "table"},
      {"window_screenshot": "window.png"},
      {"screenshot": "one_shot.png"}
    ])",
                          std::to_string(kWidth) + "x" + std::to_string(kHeight));
    ASSERT_EQ(r.code, 0) << r.err;
    double first = report_figure(r.out, "table", "first_frame_ms"),
           refined = report_figure(r.out, "table", "refined_ms");
    double parts = report_figure(r.out, "table", "table_parts");
    std::printf("[ editor   ] table edit: first frame %.0f ms, refined %.0f ms, table built in %.0f parts\n", first,
                refined, parts);
    EXPECT_GE(first, 0.0) << r.out;
    EXPECT_GE(refined, first) << r.out;
    EXPECT_GE(parts, 2.0) << "the table was built at once (or not rebuilt): " << r.out;
    Image window = load(dir / "window.png"), one_shot = load(dir / "one_shot.png");
    ASSERT_EQ(one_shot.width, kWidth - kPanel);
    ASSERT_EQ(window.width, kWidth);
    size_t beyond_one_step = 0;
    for (int y = 0; y < kAboveStatus; ++y)
        for (int x = 0; x < kWidth - kPanel; ++x)
            for (int c = 0; c < 3; ++c)
                beyond_one_step += std::abs(window.at(kPanel + x, y, c) - one_shot.at(x, y, c)) > 1.5f / 255.0f;
    EXPECT_EQ(beyond_one_step, 0u) << "the refined table frame is not the one-shot table frame";
}

// Lights refitted in the background, the map turned, shadows computed in the background, new hair: each
// waits for its work, then shows in the frame.
TEST(Editor, LightsShadowsAndHairChange) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("lights_shadows_hair");
    write_text(dir / "scene.json", R"({
      "hair": {"procedural": {"style": "head", "strands": 500, "segments": 8, "radius": 0.05}},
      "lights": {"env": ")" + std::string(HAIRSHADE_SOURCE_DIR) +
                                       R"(/data/envmaps/studio.exr", "count": 2},
      "render": {"samples": 4, "max_shades": 1}
    })");
    write_text(dir / "script.json", R"([
      {"panel": false},
      {"screenshot": "two.png"},
      {"lights": 3},
      {"report": "three lights"},
      {"screenshot": "three.png"},
      {"env_rotation": 90},
      {"screenshot": "turned.png"},
      {"shadows": true},
      {"screenshot": "shadowed.png"},
      {"view": "transmittance"},
      {"screenshot": "transmittance.png"},
      {"view": "shaded"},
      {"set": "render.exposure=1"},
      {"screenshot": "brighter.png"},
      {"hair": "procedural:curly"},
      {"report": "curly"},
      {"screenshot": "curly.png"}
    ])");
    CliRun r = run_editor("--scene " + (dir / "scene.json").string() + " --script " + (dir / "script.json").string() +
                              " --size 128x96 --viewport-scale 1",
                          dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("report three lights: frame"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("| 3 lights |"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("fitting 3 SRBF lights: done"), std::string::npos) << r.err;
    Image two = load(dir / "two.png"), three = load(dir / "three.png"), turned = load(dir / "turned.png");
    Image shadowed = load(dir / "shadowed.png"), transmittance = load(dir / "transmittance.png");
    Image brighter = load(dir / "brighter.png"), curly = load(dir / "curly.png");
    ASSERT_EQ(two.width, 128);
    EXPECT_GT(differing(two, three), 100u) << "the refit did not change the frame";
    EXPECT_EQ(differing(two, three, 0, 0, 128, 8), 0u) << "the background is the map, not the lights: it stays";
    EXPECT_GT(differing(three, turned), 100u)
        << "turning the map did not turn the lights (the studio's background is the same all round)";
    EXPECT_GT(differing(turned, shadowed), 100u) << "self-shadowing did not change the frame";
    EXPECT_EQ(differing(turned, shadowed, 0, 0, 128, 8), 0u) << "self-shadowing changed the background";
    EXPECT_NEAR(transmittance.at(2, 2, 0), 0.0f, 1e-6f) << "the transmittance view has no background";
    EXPECT_GT(differing(shadowed, brighter, 0, 0, 128, 8), 100u) << "exposure did not brighten the background";
    EXPECT_GT(differing(brighter, curly), 100u);
    EXPECT_NE(r.out.find("report curly"), std::string::npos);
}

TEST(Editor, BadScriptsAndFilesExitTwoWithAMessage) {
    if (!have_xvfb()) GTEST_SKIP() << "xvfb-run not installed (scripts/install_deps.sh installs xvfb)";
    const fs::path dir = fresh_dir("bad");
    write_text(dir / "scene.json", kSheetScene);
    write_text(dir / "broken_preset.json", R"({"params": {"eta": "high"}})");
    struct Case {
        const char* name;
        std::string script;
        const char* message;
    };
    const Case cases[] = {
        {"not_json", "[{", "not valid JSON"},
        {"not_a_list", R"({"set": "eta=1.6"})", "JSON list of actions"},
        {"unknown_action", R"([{"fly": 1}])", "no known action"},
        {"bad_option", R"([{"orbit": [1, 2], "speed": 3}])", "unknown option 'speed'"},
        {"bad_value", R"([{"orbit": "left"}])", "needs [yaw_deg, pitch_deg]"},
        {"bad_parameter", R"([{"set": "eta=9"}])", "'eta' = 9"},
        {"unknown_key", R"([{"set": "render.colour=1"}])", "unknown key 'colour'"},
        {"missing_preset", R"([{"load_preset": "missing.json"}])", "cannot open preset"},
        {"bad_preset", R"([{"load_preset": "broken_preset.json"}])", "expected a number"},
        {"missing_hair", R"([{"hair": "missing.hair"}])", "missing.hair"},
        {"missing_map", R"([{"env": "missing.exr"}])", "missing.exr"},
        {"nothing_to_undo", R"([{"undo": 1}])", "nothing (more) to undo"},
        {"bad_screenshot", R"([{"screenshot": "x.jpg"}])", ".png or .exr"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        write_text(dir / (std::string(c.name) + ".json"), c.script);
        CliRun r = run_editor("--scene " + (dir / "scene.json").string() + " --script " +
                                  (dir / (std::string(c.name) + ".json")).string() + " --size 128x96",
                              dir);
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected \"" << c.message << "\" in: " << r.err;
    }
    CliRun missing_scene = run_editor("--scene " + (dir / "missing.json").string(), dir);
    EXPECT_EQ(missing_scene.code, 2);
    EXPECT_NE(missing_scene.err.find("cannot open scene file"), std::string::npos) << missing_scene.err;
    CliRun missing_script = run_editor("--script " + (dir / "missing_script.json").string(), dir);
    EXPECT_EQ(missing_script.code, 2);
    EXPECT_NE(missing_script.err.find("cannot open script"), std::string::npos) << missing_script.err;
}

TEST(Editor, WithoutADisplayExitsTwo) {
    const fs::path dir = fresh_dir("no_display");
    for (const std::string& args : {std::string(""), std::string("--viewport-scale 0.5")}) {
        CliRun r = run_editor(args, dir, false);
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find("needs a display"), std::string::npos) << r.err;
    }
    // `hairshade` with no subcommand is the editor
    const std::string log = (dir.parent_path() / "no_display_bare.err").string();
    int status = std::system(
        ("env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(HAIRSHADE_BIN) + " > /dev/null 2> " + log).c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2);
    EXPECT_NE(slurp(log).find("needs a display"), std::string::npos) << slurp(log);
}

// A sheet of 200 vertical strands seen square-on (orthographic): strand k lies at x = -5 + 10 (k + 0.5) / 200.
struct SheetRender {
    std::unique_ptr<GlContext> context = create_headless_context(Backend::Auto);
    StrandSet hair;
    HairRenderer renderer;
    Camera camera;
    RenderSettings settings;
    SheetRender() {
        ProceduralHair spec;
        spec.style = "sheet", spec.strands = 200, spec.segments = 4, spec.radius = 0.02f;
        hair = generate_hair(spec);
        renderer.set_hair(hair);
        renderer.set_lights(studio_lights(2));
        settings.width = 100, settings.height = 100, settings.background = false;
        camera.orthographic = true;
        frame_bounds(camera, bounds_of(hair), 1.0f);
    }
    // the strand's x on screen, in pixels from the left
    float strand_x_px(uint32_t k) const {
        float x = hair.points[hair.strand_start[k]].x;
        return (x - camera.target.x) / camera.ortho_height * float(settings.width) + 0.5f * float(settings.width);
    }
};

TEST(EditorRenderer, StrandsInADiscAreTheStrandsDrawnThere) {
    SheetRender s;
    s.renderer.render(s.camera, s.settings);
    std::vector<uint32_t> ids = s.renderer.strands_in_disc(50.0f, 50.0f, 3.0f);
    ASSERT_FALSE(ids.empty());
    EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
    EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end()) << "an id twice";
    for (uint32_t k : ids) {
        ASSERT_LT(k, 200u);
        EXPECT_NEAR(s.strand_x_px(k), 50.0f, 3.0f + 1.0f) << "strand " << k << " is not under the disc";
    }
    // every strand whose centre line crosses the disc's middle row well inside it is found
    for (uint32_t k = 0; k < 200; ++k) {
        if (std::abs(s.strand_x_px(k) - 50.0f) < 2.0f) {
            EXPECT_TRUE(std::binary_search(ids.begin(), ids.end(), k)) << k;
        }
    }
    EXPECT_TRUE(s.renderer.strands_in_disc(-20.0f, 50.0f, 3.0f).empty()) << "a disc off the frame";
    EXPECT_EQ(s.renderer.frame_width(), 100);
    EXPECT_EQ(s.renderer.frame_height(), 100);
}

TEST(EditorRenderer, ModifiersInPlaceMatchAFullUploadAndKeepTheMajorAxes) {
    SheetRender s;
    FiberParams p;
    p.eccentricity = 0.9; // the TRT lobe reads each strand's major axis, which the update must keep
    s.renderer.set_params(p);
    s.renderer.render(s.camera, s.settings);
    Image before = s.renderer.read_linear();
    std::vector<glm::vec4> painted = s.hair.modifiers;
    for (size_t k = 0; k < 200; k += 3) painted[k] = glm::vec4(4.0f, 2.0f, 0.5f, 1.7f);
    s.renderer.set_strand_modifiers(painted);
    s.renderer.render(s.camera, s.settings);
    Image in_place = s.renderer.read_linear();
    StrandSet uploaded = s.hair;
    uploaded.modifiers = painted;
    s.renderer.set_hair(uploaded);
    s.renderer.render(s.camera, s.settings);
    Image full = s.renderer.read_linear();
    EXPECT_GT(differing(before, in_place), 500u);
    EXPECT_TRUE(identical(in_place, full)) << differing(in_place, full) << " pixels differ from a full upload";
    s.renderer.set_strand_modifiers(s.hair.modifiers);
    s.renderer.render(s.camera, s.settings);
    EXPECT_TRUE(identical(before, s.renderer.read_linear())) << "unpainted again is not the first image";
    EXPECT_THROW(s.renderer.set_strand_modifiers(std::vector<glm::vec4>(3, glm::vec4(1.0f))), std::invalid_argument);
}

} // namespace
} // namespace hairshade
