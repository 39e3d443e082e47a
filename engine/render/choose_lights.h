// "Model no more than a scene needs": the smallest number of SRBF lights whose rendered hair stays within
// an error budget of the reference method under the same environment map.
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include "image/env_map.h"
#include "scattering/fiber_params.h"
#include "fit/light_count.h"

namespace hairshade {

// The probe both the choice and the report (tests/bench/env_study.cpp) measure with: a procedural head
// (1,500 strands) at width x 3/4 width, the given fibre, background off, rendered once by the reference
// under the map; error_with(lights) is xu's relative L1 over the hair against it. Needs a current GL
// 4.3 context for its whole life.
class HairErrorProbe {
public:
    HairErrorProbe(const EnvironmentMap& map, const FiberParams& params, int width = 96,
                   int reference_directions = 6144);
    ~HairErrorProbe();
    double error_with(const std::vector<SrbfLight>& lights);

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
