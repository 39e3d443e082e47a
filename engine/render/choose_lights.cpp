// The light-count choice: a probe head rendered by the reference once and by xu for each N.
#include "render/choose_lights.h"

#include "hair/procedural.h"
#include "render/hair_renderer.h"
#include "fit/fit_cache.h"

namespace hairshade {

struct HairErrorProbe::Impl {
    HairRenderer renderer;
    Camera camera;
    RenderSettings settings;
    Image reference;
};

HairErrorProbe::HairErrorProbe(const EnvironmentMap& map, const FiberParams& params, int width,
                               int reference_directions)
    : impl_(std::make_unique<Impl>()) {
    ProceduralHair probe;
    probe.strands = 1500, probe.segments = 16, probe.radius = 0.04f, probe.wave = 0.6f;
    StrandSet hair = generate_hair(probe);
    Impl& p = *impl_;
    p.camera.yaw_deg = 25.0f, p.camera.pitch_deg = 8.0f;
    p.settings.width = width, p.settings.height = width * 3 / 4, p.settings.background = false; // the hair alone
    frame_bounds(p.camera, bounds_of(hair), float(p.settings.width) / float(p.settings.height));
    p.renderer.set_hair(hair);
    p.renderer.set_params(params);
    p.renderer.set_reference_directions(cube_directions(map, reference_directions));
    RenderSettings ref = p.settings;
    ref.method = ShadingMethod::Reference;
    p.renderer.render(p.camera, ref);
    p.reference = p.renderer.read_linear();
}

HairErrorProbe::~HairErrorProbe() = default;

double HairErrorProbe::error_with(const std::vector<SrbfLight>& lights) {
    impl_->renderer.set_lights(lights);
    impl_->renderer.render(impl_->camera, impl_->settings);
    return relative_difference(impl_->renderer.read_linear(), impl_->reference).l1;
}

LightCountChoice choose_light_count(const EnvironmentMap& map, const FiberParams& params, double budget,
                                    const SrbfFitOptions& fit_options, const LightTrialFn& progress,
                                    int reference_directions) {
    HairErrorProbe probe(map, params, 96, reference_directions);
    LightCountChoice choice;
    for (int n = 1; n <= 128; n *= 2) {
        SrbfFitOptions o = fit_options;
        o.lights = n;
        o.progress = {};
        SrbfFitResult fit = fit_srbf_lights_cached(map, o, default_fit_cache_dir());
        LightCountTrial t{n, probe.error_with(fit.lights), fit.seconds};
        choice.trials.push_back(t);
        if (progress) progress(t);
        choice.lights = n;
        choice.image_error = t.image_error;
        if (t.image_error <= budget) break;
    }
    return choice;
}

LightCountStep light_count_by_rendering() {
    return [](const EnvironmentMap& map, const FiberParams& params, double budget, const SrbfFitOptions& fit_options,
              const LightTrialFn& trial) { return choose_light_count(map, params, budget, fit_options, trial); };
}

} // namespace hairshade
