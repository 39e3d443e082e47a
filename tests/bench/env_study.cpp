// hairshade_env_study: the SRBF fit's error against N for environment maps, with fit time, and the hair
// image error against the reference for the same N (scripts/env_fit_report.py plots its CSV).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <CLI/CLI.hpp>

#include "gpu/gl_context.h"
#include "input_error.h"
#include "render/choose_lights.h"
#include "fit/fit_cache.h"

using namespace hairshade;

int main(int argc, char** argv) {
    std::vector<std::string> maps, hair_maps;
    std::vector<int> counts = {1, 2, 4, 8, 16, 32, 64, 128};
    int probe_width = 96;
    CLI::App app{"SRBF fit error and hair image error against N; CSV on stdout"};
    app.add_option("--maps", maps, "environment maps to fit")->required();
    app.add_option("--hair-maps", hair_maps,
                   "maps (among --maps) whose hair image error against the reference is measured");
    app.add_option("--counts", counts, "values of N");
    app.add_option("--probe-width", probe_width, "width of the hair probe image");
    CLI11_PARSE(app, argc, argv);
    try {
        std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
        std::printf("map,lights,fit_seconds,radiance_rel_l2,fit_radiance_rel_l2,diffuse_rel_error,glossy_rel_error,"
                    "hair_image_error\n");
        for (const std::string& path : maps) {
            EnvironmentMap map = load_environment_map(path, RepairPolicy::Reject);
            // the file's name; the project's own maps (data/envmaps) as bundled-NAME, apart from Blender's
            std::string label = path.substr(path.find_last_of('/') + 1);
            if (path.find("data/envmaps/") != std::string::npos) label = "bundled-" + label;
            bool hair = std::find(hair_maps.begin(), hair_maps.end(), path) != hair_maps.end();
            std::unique_ptr<HairErrorProbe> probe =
                hair ? std::make_unique<HairErrorProbe>(map, FiberParams{}, probe_width) : nullptr;
            for (int n : counts) {
                SrbfFitOptions o;
                o.lights = n;
                SrbfFitResult r = fit_srbf_lights_cached(map, o, default_fit_cache_dir());
                double hair_error = probe ? probe->error_with(r.lights) : NAN;
                std::printf("%s,%d,%.3f,%.5f,%.5f,%.5f,%.5f,%.5f\n", label.c_str(), n, r.seconds, r.radiance_rel_l2,
                            r.fit_radiance_rel_l2, r.diffuse_rel_error, r.glossy_rel_error, hair_error);
                std::fflush(stdout);
                std::fprintf(stderr, "%s N = %d: %.1f s\n", path.c_str(), n, r.seconds);
            }
        }
    } catch (const InputError& e) {
        std::fprintf(stderr, "hairshade_env_study: %s\n", e.what());
        return 2;
    }
    return 0;
}
