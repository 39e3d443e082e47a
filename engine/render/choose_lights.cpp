// The probe render (a subject rendered by the reference once and by any configuration after), and the
// light-count choice on it: a probe head rendered by xu for each N.
#include "render/choose_lights.h"

#include <chrono>
#include <map>
#include <utility>

#include "hair/procedural.h"
#include "fit/fit_cache.h"

namespace hairshade {

struct HairErrorProbe::Impl {
    ProbeSubject subject;
    HairRenderer renderer;
    // one a light count and shadow resolution: the trials go back and forth between a few of them
    std::map<std::pair<size_t, int>, std::unique_ptr<SelfShadowing>> shadowing;
    Image reference;
    double reference_ms = 0.0;

    void shadow_for(const std::vector<SrbfLight>& lights, const ShadowOptions& shadows) {
        if (shadows.enabled) {
            std::unique_ptr<SelfShadowing>& sh = shadowing[{lights.size(), shadows.resolution}];
            if (!sh) sh = std::make_unique<SelfShadowing>();
            sh->update(subject.hair, lights, shadows, {}, &subject.head);
            renderer.set_shadowing(&sh->volume(), &sh->grid(), shadows.extinction);
        } else {
            renderer.set_shadowing(nullptr, nullptr, 0.0f);
        }
    }
};

namespace {

ProbeSubject procedural_probe(const EnvironmentMap& map, const FiberParams& params, int width,
                              int reference_directions) {
    ProceduralHair probe;
    probe.strands = 1500, probe.segments = 16, probe.radius = 0.04f, probe.wave = 0.6f;
    ProbeSubject s;
    s.hair = generate_hair(probe);
    s.params = params;
    s.camera.yaw_deg = 25.0f, s.camera.pitch_deg = 8.0f;
    s.settings.width = width, s.settings.height = width * 3 / 4, s.settings.background = false; // the hair alone
    frame_bounds(s.camera, bounds_of(s.hair), float(s.settings.width) / float(s.settings.height));
    s.reference_directions = cube_directions(map, reference_directions);
    return s;
}

double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

HairErrorProbe::HairErrorProbe(const EnvironmentMap& map, const FiberParams& params, int width,
                               int reference_directions)
    : HairErrorProbe(procedural_probe(map, params, width, reference_directions), {}) {}

HairErrorProbe::HairErrorProbe(ProbeSubject subject, const std::vector<SrbfLight>& reference_lights)
    : impl_(std::make_unique<Impl>()) {
    Impl& p = *impl_;
    p.subject = std::move(subject);
    p.renderer.set_hair(p.subject.hair);
    p.renderer.set_head(p.subject.head);
    p.renderer.set_params(p.subject.params);
    if (p.subject.reference_directions.empty()) return;
    auto t = std::chrono::steady_clock::now();
    p.renderer.set_reference_directions(p.subject.reference_directions);
    RenderSettings ref = p.subject.settings;
    ref.method = ShadingMethod::Reference;
    ref.shadows = p.subject.shadows.enabled && !reference_lights.empty();
    if (ref.shadows) {
        p.renderer.set_lights(reference_lights);
        p.shadow_for(reference_lights, p.subject.shadows);
    }
    p.renderer.render(p.subject.camera, ref);
    p.reference = p.renderer.read_linear();
    p.reference_ms = ms_since(t);
}

HairErrorProbe::~HairErrorProbe() = default;

double HairErrorProbe::error_with(const std::vector<SrbfLight>& lights) {
    ProbeRender r = render(impl_->subject.settings, lights, impl_->subject.shadows);
    return relative_difference(r.image, impl_->reference).l1;
}

ProbeRender HairErrorProbe::render(const RenderSettings& settings, const std::vector<SrbfLight>& lights,
                                   const ShadowOptions& shadows, const Camera* camera) {
    Impl& p = *impl_;
    auto t = std::chrono::steady_clock::now();
    p.renderer.set_lights(lights);
    p.shadow_for(lights, shadows);
    RenderSettings s = settings;
    s.shadows = shadows.enabled;
    ProbeRender r;
    r.stats = p.renderer.render(camera ? *camera : p.subject.camera, s);
    r.image = p.renderer.read_linear();
    r.ms = ms_since(t);
    return r;
}

const Image& HairErrorProbe::reference() const { return impl_->reference; }
double HairErrorProbe::reference_ms() const { return impl_->reference_ms; }
const ProbeSubject& HairErrorProbe::subject() const { return impl_->subject; }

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
