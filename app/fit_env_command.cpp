// `hairshade fit-env`: map -> SRBF fit (progress on stderr) -> atomic lights JSON with the fit's errors, optional preview EXR.
#include "fit_env_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "image/env_map.h"
#include "image/image.h"
#include "input_error.h"
#include "io/file_names.h"
#include "io/atomic_file.h"
#include "srbf/srbf_lights.h"
#include "image/env_sampling.h"
#include "fit/fit.h"

namespace hairshade {

CLI::App* add_fit_env_command(CLI::App& app, FitEnvOptions& o) {
    CLI::App* cmd = app.add_subcommand("fit-env", "Fit N Gaussian SRBF lights to an environment map (equirectangular "
                                                  ".exr or .hdr) and write them as a lights file");
    cmd->add_option("--in", o.in, "environment map: latitude-longitude, 2:1, .exr or .hdr")->required();
    cmd->add_option("--lights", o.lights, "number of SRBF lights, 1 .. 128")->required()->check(CLI::Range(1, 128));
    cmd->add_option("--out", o.out,
                    "lights file to write (.json; written atomically): {\"srbf\": [...], \"fit\": {...}}")
        ->required();
    cmd->add_option("--preview", o.preview,
                    "also write the fitted lights as an equirectangular .exr the size of the map");
    cmd->add_option("--seed", o.seed,
                    "seed of the k-means++ initialisation (the same seed gives the same lights; default " +
                        std::to_string(o.seed) + ")");
    cmd->add_flag("--repair", o.repair,
                  "set NaN, infinite and negative texels to 0 (with a warning) instead of refusing the map (texels "
                  "barely below 0, from compression, are set to 0 with a warning either way); a scene's lights.repair");
    cmd->add_flag("--quiet", o.quiet, "no progress on stderr");
    return cmd;
}

namespace {

namespace fs = std::filesystem;

// The output's folder must exist and be writable, and the output must not be a folder: checked before the
// fit, so that a bad destination costs nothing.
void check_destination(const std::string& flag, const std::string& path, const std::string& extension) {
    if (lower_extension(path) != extension) throw InputError(flag + " " + path + ": the file must end in " + extension);
    const fs::path parent = fs::path(path).parent_path();
    const fs::path dir = parent.empty() ? fs::path(".") : parent;
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(flag + " " + path + ": the folder " + dir.string() + " does not exist");
    if (::access(dir.c_str(), W_OK) != 0)
        throw InputError(flag + " " + path + ": the folder " + dir.string() + " is not writable");
    if (fs::is_directory(path, ec)) throw InputError(flag + " " + path + " is a folder");
}

nlohmann::json fit_record(const FitEnvOptions& o, const EnvironmentMap& map, const SrbfFitOptions& fo,
                          const SrbfFitResult& r) {
    return {{"lights", fo.lights},
            {"seed", fo.seed},
            {"source", o.in},
            {"map_width", map.radiance.width},
            {"map_height", map.radiance.height},
            {"fit_width", fo.fit_width},
            {"seconds", r.seconds},
            {"iterations", r.iterations},
            {"radiance_rel_l2", r.radiance_rel_l2},
            {"fit_radiance_rel_l2", r.fit_radiance_rel_l2},
            {"diffuse_rel_error", r.diffuse_rel_error},
            {"glossy_rel_error", r.glossy_rel_error},
            {"glossy_lambda", kGlossyMeasureLambda},
            {"warnings", map.warnings}};
}

} // namespace

int run_fit_env(const FitEnvOptions& o) {
    check_destination("--out", o.out, ".json");
    if (!o.preview.empty()) {
        check_destination("--preview", o.preview, ".exr");
        if (fs::absolute(o.preview) == fs::absolute(o.out)) throw InputError("--preview and --out name the same file");
    }
    const EnvironmentMap map = load_environment_map(o.in, o.repair ? RepairPolicy::Repair : RepairPolicy::Reject);
    for (const std::string& w : map.warnings) std::fprintf(stderr, "hairshade: warning: %s\n", w.c_str());

    SrbfFitOptions fo;
    fo.lights = o.lights;
    fo.seed = o.seed;
    if (!o.quiet) fo.progress = stderr_progress("fit-env");
    const SrbfFitResult fit = fit_srbf_lights(map, fo);

    if (!o.preview.empty()) {
        auto radiance = [&](const glm::vec3& w) { return srbf_radiance(fit.lights, w); };
        write_image(o.preview, equirect_image(radiance, map.radiance.width, map.radiance.height));
    }
    nlohmann::json j = lights_to_json(fit.lights);
    j["fit"] = fit_record(o, map, fo, fit);
    write_file_atomically(o.out, j.dump(2) + "\n", "--out");

    std::printf("fitted %d SRBF lights to %s (%dx%d) in %.2f s, %d iterations: %s\n", o.lights, o.in.c_str(),
                map.radiance.width, map.radiance.height, fit.seconds, fit.iterations,
                fit_error_summary(fit, true).c_str());
    std::printf("wrote %s%s%s\n", o.out.c_str(), o.preview.empty() ? "" : " and ", o.preview.c_str());
    return 0;
}

} // namespace hairshade
