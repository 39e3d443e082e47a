// hairshade: command-line entry point; subcommands over the engine. Exit codes: 0 ok, 2 bad input, 1 internal.
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>

#include "edit_command.h"
#include "eval_command.h"
#include "fit_env_command.h"
#include "input_error.h"
#include "render/camera.h"
#include "render/render_settings.h"
#include "scene/budget_settings.h"
#include "render/self_shadowing.h"
#include "render_command.h"
#include "scattering/fiber_params.h"

namespace {

int list_params() {
    hairshade::FiberParams d;
    std::cout << "parameter      default           valid range        typical (Table 1)   meaning\n";
    for (const hairshade::ParamSpec& s : hairshade::param_specs()) {
        char def[64], range[64], typical[64];
        if (s.field)
            std::snprintf(def, sizeof def, "%g", d.*s.field);
        else
            std::snprintf(def, sizeof def, "[%g,%g,%g]", d.sigma_a[0], d.sigma_a[1], d.sigma_a[2]);
        std::snprintf(range, sizeof range, "%g .. %g %s", s.min, s.max, s.unit);
        std::snprintf(typical, sizeof typical, "%g .. %g", s.typical_min, s.typical_max);
        std::printf("%-14s %-17s %-18s %-19s %s\n", s.name, def, range, typical, s.meaning);
    }
    return 0;
}

// One line a key of a settings table: key, type, default (the struct's own), valid values, meaning.
template <class S>
void print_settings(const char* section, const std::vector<hairshade::SettingSpec<S>>& specs) {
    const S defaults{};
    for (const hairshade::SettingSpec<S>& s : specs) {
        std::string valid = s.range.text(s.unit);
        if (auto c = std::get_if<hairshade::ChoiceField<S>>(&s.field)) valid = hairshade::choice_names(*c);
        if (std::holds_alternative<bool S::*>(s.field)) valid = "true, false";
        std::printf("%-28s %-6s %-9s %-27s %s\n", (std::string(section) + "." + s.key).c_str(),
                    hairshade::setting_type_name(s), hairshade::setting_value_text(s, defaults).c_str(), valid.c_str(),
                    s.meaning);
    }
}

int list_settings() {
    std::cout
        << "The scene's render, camera, shadows and shading keys: set them in a scene file's objects or with --set "
           "KEY=VALUE (render, edit).\nThe default is a scene's without the key; data/scenes/default.json, "
           "which render and edit use without --scene, sets some.\n\n";
    std::cout << "key                          type   default   valid                       meaning\n";
    print_settings("render", hairshade::render_settings_spec());
    print_settings("render", hairshade::budget_settings_spec());
    print_settings("camera", hairshade::camera_settings_spec());
    print_settings("shadows", hairshade::shadow_settings_spec());
    print_settings("shading", hairshade::shading_settings_spec());
    print_settings("xu", hairshade::xu_settings_spec());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"hairshade: hair appearance editing with the Marschner fibre model under Gaussian SRBF "
                 "environment light (Xu et al. 2011)"};
    app.require_subcommand(0, 1);

    CLI::App* eval = app.add_subcommand("eval", "Evaluate S and the convolution I(wo; xi, lambda): JSON request on "
                                                "stdin, JSON answer on stdout (see README)");
    std::string format = "json";
    int threads = int(std::max(1u, std::thread::hardware_concurrency()));
    eval->add_option("--format", format, "json (the DESIGN §5 answer) or table (luminance per lobe)")
        ->check(CLI::IsMember({"json", "table"}));
    eval->add_option("--threads", threads, "worker threads")->check(CLI::Range(1, 256));

    CLI::App* params = app.add_subcommand("params", "List the scattering parameters, defaults and ranges");
    CLI::App* settings = app.add_subcommand(
        "settings", "List the scene's render, camera and shadows keys (what --set takes besides the parameters): type, "
                    "default, valid values and meaning");

    hairshade::RenderOptions render_options;
    CLI::App* render = hairshade::add_render_command(app, render_options);

    hairshade::FitEnvOptions fit_env_options;
    CLI::App* fit_env = hairshade::add_fit_env_command(app, fit_env_options);

    // the editor: `hairshade edit [options]`, or `hairshade [options]` with no subcommand
    hairshade::EditOptions edit_options;
    hairshade::add_edit_command(app, edit_options);
    hairshade::add_edit_options(app, edit_options);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }

    try {
        if (*eval) {
            hairshade::run_eval(std::cin, std::cout, std::cerr,
                                format == "table" ? hairshade::EvalFormat::Table : hairshade::EvalFormat::Json,
                                threads);
            return 0;
        }
        if (*params) return list_params();
        if (*settings) return list_settings();
        if (*render) return hairshade::run_render(render_options);
        if (*fit_env) return hairshade::run_fit_env(fit_env_options);
        return hairshade::run_edit(edit_options); // `edit`, or no subcommand

    } catch (const hairshade::InputError& e) {
        std::cerr << "hairshade: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "hairshade: internal error: " << e.what() << "\n";
        return 1;
    }
}
