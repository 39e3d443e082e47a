// "Model no more than a scene needs": the probe render that measures a configuration's hair error, and the
// smallest number of SRBF lights whose rendered hair stays within an error budget of the reference under the
// same environment map (lights.count "auto"; the error budget, scene/error_budget.h, uses the same probe).
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include "fit/light_count.h"
#include "hair/head_mesh.h"
#include "hair/strands.h"
#include "image/env_map.h"
#include "image/env_sampling.h"
#include "image/image.h"
#include "render/camera.h"
#include "render/hair_renderer.h"
#include "render/self_shadowing.h"
#include "scattering/fiber_params.h"

namespace hairshade {

// What a probe renders: the hair (with its modifiers), the head, a camera framed for the probe's size, the
// fibre, the probe's settings (its size; background off: the hair alone), the shadows, and the reference's
// directions (empty: no reference render).
struct ProbeSubject {
    StrandSet hair;
    HeadMesh head;
    Camera camera;
    FiberParams params;
    RenderSettings settings;
    ShadowOptions shadows;
    std::vector<EnvDirection> reference_directions;
};

// One probe render: the linear image, its frame statistics and the wall time of the render with the
// self-shadowing's update for its lights (what the configuration costs to get to the screen).
struct ProbeRender {
    Image image;
    FrameStats stats;
    double ms = 0.0;
};

// The probe both the choices and the report (tests/bench/env_study.cpp) measure with. The first constructor
// is lights.count "auto"'s: a procedural head (1,500 strands) at width x 3/4 width, the given fibre,
// background off, no shadows, rendered once by the reference under the map; error_with(lights) is xu's
// relative L1 over the hair against it. The second renders a given subject (the error budget: the scene's own
// hair, head, camera and shadows at a small size), by the reference once when it has directions, and any
// configuration of it by render(). Needs a current GL 4.3 context for its whole life.
class HairErrorProbe {
public:
    HairErrorProbe(const EnvironmentMap& map, const FiberParams& params, int width = 96,
                   int reference_directions = 6144);
    // `reference_lights` give the reference's self-shadowing grid (the reference marches the density volume).
    HairErrorProbe(ProbeSubject subject, const std::vector<SrbfLight>& reference_lights);
    ~HairErrorProbe();
    double error_with(const std::vector<SrbfLight>& lights);
    // The subject under `lights` with these settings (the probe's size is the caller's) and shadow options,
    // seen by the subject's camera or by `camera`.
    ProbeRender render(const RenderSettings& settings, const std::vector<SrbfLight>& lights,
                       const ShadowOptions& shadows, const Camera* camera = nullptr);
    const Image& reference() const; // empty without reference directions
    double reference_ms() const;
    const ProbeSubject& subject() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Tries N = 1, 2, 4, ..., 128 on a small probe render (a procedural head, 96 x 72, the scene's fibre
// parameters) until the error is within `budget`. Fits go through the fit cache. Needs a current GL 4.3
// context. `progress` gets a line per trial.
LightCountChoice choose_light_count(const EnvironmentMap& map, const FiberParams& params, double budget,
                                    const SrbfFitOptions& fit_options, const LightTrialFn& progress = {},
                                    int reference_directions = 6144);

// choose_light_count as the step build_scene takes for lights.count "auto" (scene/scene.h); the GL context
// must be current on the thread that builds the scene.
LightCountStep light_count_by_rendering();

} // namespace hairshade
