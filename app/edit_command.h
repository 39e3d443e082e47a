// `hairshade [edit]`: the editor window on a scene (DESIGN §5), optionally driven by a script.
#pragma once
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace hairshade {

struct EditOptions {
    std::string scene;             // default: the bundled data/scenes/default.json
    std::string script;            // JSON list of actions (app/editor/script.h); exits when done
    float viewport_scale = 0.0f;   // the hair's pixels per window pixel; 0: auto (0.3 on a software GL, else 1)
    std::string size = "1280x800"; // the window, WxH
    std::vector<std::string> overrides;
};

// Adds the editor's options to `command` (the edit subcommand, and the top level for `hairshade` alone).
void add_edit_options(CLI::App& command, EditOptions& options);
CLI::App* add_edit_command(CLI::App& app, EditOptions& options);

// Opens the window and runs the editor. Throws InputError (exit 2) for no display, a bad scene or script.
int run_edit(const EditOptions& options);

} // namespace hairshade
