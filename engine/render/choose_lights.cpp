// The light-count choice: a probe head rendered by the reference once and by xu for each N.
#include "render/choose_lights.h"

#include <cmath>

#include "hair/procedural.h"
#include "render/hair_renderer.h"
#include "srbf/fit_cache.h"

namespace hairshade {

namespace {

double relative_l1(const Image& a, const Image& b) {
    double diff = 0.0, base = 0.0;
    for (size_t i = 0; i < b.pixels.size(); ++i) {
        diff += std::abs(double(a.pixels[i]) - b.pixels[i]);
        base += std::abs(double(b.pixels[i]));
    }
    return diff / std::max(base, 1e-30);
}

} // namespace

LightCountChoice choose_light_count(const EnvironmentMap& map, const FiberParams& params, double budget,
                                    const SrbfFitOptions& fit_options,
                                    const std::function<void(const LightCountTrial&)>& progress,
                                    int reference_directions) {
    ProceduralHair probe;
    probe.strands = 1500, probe.segments = 16, probe.radius = 0.04f, probe.wave = 0.6f;
    StrandSet hair = generate_hair(probe);
    Camera camera;
    camera.yaw_deg = 25.0f, camera.pitch_deg = 8.0f;
    RenderSettings s;
    s.width = 96, s.height = 72, s.background = false; // the hair alone is compared
    frame_bounds(camera, bounds_of(hair), float(s.width) / float(s.height));

    HairRenderer renderer;
    renderer.set_hair(hair);
    renderer.set_params(params);
    renderer.set_reference_directions(cube_directions(map, reference_directions));
    RenderSettings ref = s;
    ref.method = ShadingMethod::Reference;
    renderer.render(camera, ref);
    Image reference = renderer.read_linear();

    LightCountChoice choice;
    for (int n = 1; n <= 128; n *= 2) {
        SrbfFitOptions o = fit_options;
        o.lights = n;
        o.progress = {};
        SrbfFitResult fit = fit_srbf_lights_cached(map, o, default_fit_cache_dir());
        renderer.set_lights(fit.lights);
        renderer.render(camera, s);
        LightCountTrial t{n, relative_l1(renderer.read_linear(), reference), fit.seconds};
        choice.trials.push_back(t);
        if (progress) progress(t);
        choice.lights = n;
        choice.image_error = t.image_error;
        if (t.image_error <= budget) break;
    }
    return choice;
}

} // namespace hairshade
