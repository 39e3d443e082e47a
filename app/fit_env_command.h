// `hairshade fit-env`: fit N Gaussian SRBF lights to an environment map and write them as a lights file (DESIGN §5).
#pragma once
#include <cstdint>
#include <string>

namespace CLI {
class App;
}

namespace hairshade {

struct FitEnvOptions {
    std::string in;
    int lights = 0;
    std::string out;
    std::string preview;
    uint32_t seed = 1;
    bool repair = false;
    bool quiet = false;
};

// Registers the subcommand and its flags on `app`; returns the subcommand.
CLI::App* add_fit_env_command(CLI::App& app, FitEnvOptions& options);

// Runs it: the lights file {"srbf": [...], "fit": {...}} written atomically, and the optional preview EXR.
// Throws InputError for bad input (exit 2), before anything is written.
int run_fit_env(const FitEnvOptions& options);

} // namespace hairshade
