// `hairshade render`: a headless (or hidden-window) render of a scene to PNG or EXR (DESIGN §5).
#pragma once
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace hairshade {

struct RenderOptions {
    std::string scene;
    std::string hair;
    std::string env;
    int lights = 0; // 0: as the scene says
    std::string method;
    int width = 0, height = 0;
    std::string backend = "auto";
    std::vector<std::string> overrides;
    std::string out;
    bool shadows = false;
    bool quiet = false;
    std::string budget; // --budget E: render.error_budget (text, checked as the scene key is)
    // --method pathtrace only (text, checked by the path tracer: a bad value is exit 2 naming it)
    std::string spp, max_depth, seed, threads, pixel_filter;
};

// Registers the subcommand and its flags on `app`; returns the subcommand.
CLI::App* add_render_command(CLI::App& app, RenderOptions& options);

// Runs it. Throws InputError for bad input (exit 2).
int run_render(const RenderOptions& options);

} // namespace hairshade
