// `hairshade edit`: options, the display check, the script check, then the window, the editor and its loop.
#include "edit_command.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "editor/editor.h"
#include "editor/editor_window.h"
#include "editor/script.h"
#include "editor/script_runner.h"
#include "glfw_context.h"
#include "gpu/gl_driver.h"
#include "input_error.h"
#include "scene/scene.h"

namespace hairshade {

namespace {

bool display_available() {
    for (const char* variable : {"DISPLAY", "WAYLAND_DISPLAY"}) {
        const char* value = std::getenv(variable);
        if (value && *value) return true;
    }
    return false;
}

void parse_size(const std::string& s, int& w, int& h) {
    char x = 0;
    if (std::sscanf(s.c_str(), "%d%c%d", &w, &x, &h) != 3 || (x != 'x' && x != 'X') || w < 64 || h < 48 || w > 8192 ||
        h > 8192)
        throw InputError("--size " + s + ": expected WIDTHxHEIGHT, 64x48 .. 8192x8192");
}

std::string directory_of(const std::string& path) {
    std::filesystem::path parent = std::filesystem::path(path).parent_path();
    return parent.empty() ? "." : parent.string();
}

} // namespace

void add_edit_options(CLI::App& cmd, EditOptions& o) {
    cmd.add_option("--scene", o.scene, "scene file (JSON; default data/scenes/default.json)");
    cmd.add_option("--script", o.script,
                   "JSON list of actions to apply in the window, one a frame, then exit (docs/editor.md, Scripts)");
    cmd.add_option(
           "--viewport-scale", o.viewport_scale,
           "the hair's resolution as a fraction of the viewport's, 0.05 .. 1 (default: 0.5 on a software GL such as "
           "llvmpipe, where an edit shows a coarse first frame at once and refines in the next seconds; 1 on a "
           "GPU)")
        ->check(CLI::Range(0.05f, 1.0f));
    cmd.add_option("--size", o.size, "window size WIDTHxHEIGHT, 64x48 .. 8192x8192 (default " + o.size + ")");
    cmd.add_option("--set", o.overrides,
                   "override as `render --set` (eta=1.6, lights.count=8, ...; `hairshade params` and `hairshade "
                   "settings` list the keys); repeatable")
        ->take_all();
}

CLI::App* add_edit_command(CLI::App& app, EditOptions& o) {
    CLI::App* cmd =
        app.add_subcommand("edit", "Open the editor window (GLFW + Dear ImGui) on a scene; needs a display");
    add_edit_options(*cmd, o);
    return cmd;
}

int run_edit(const EditOptions& o) {
    int width = 0, height = 0;
    parse_size(o.size, width, height);
    // everything that can be checked without a window first: the script, the scene file
    std::optional<Script> script;
    if (!o.script.empty()) script = load_script(o.script);
    const std::string scene_path = o.scene.empty() ? default_scene_path() : o.scene;
    nlohmann::json j = read_scene_file(scene_path);
    for (const std::string& s : o.overrides) apply_override(j, s);
    if (!display_available())
        throw InputError(
            "the editor needs a display, and neither DISPLAY nor WAYLAND_DISPLAY is set; for images without one "
            "use `hairshade render --scene FILE --out FILE.png` (or run the editor under xvfb-run)");
    std::unique_ptr<GlfwContext> context = create_glfw_context(width, height, true, "hairshade editor");
    float scale = o.viewport_scale > 0.0f ? o.viewport_scale : software_gl(context->info().renderer) ? 0.5f : 1.0f;
    int code = 0;
    {
        Editor editor(j, directory_of(scene_path), scale);
        std::optional<ScriptRunner> runner;
        if (script) runner.emplace(std::move(*script));
        EditorWindow window(context->window(), editor, runner ? &*runner : nullptr);
        code = window.run();
        if (editor.busy()) {
            // a fit still running on its thread: leave without waiting for it (its cache write is atomic)
            std::fflush(stdout);
            std::fflush(stderr);
            std::_Exit(code);
        }
    }
    return code;
}

} // namespace hairshade
