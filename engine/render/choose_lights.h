// "Model no more than a scene needs": the smallest number of SRBF lights whose rendered hair stays within
// an error budget of the reference method under the same environment map.
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include "image/env_map.h"
#include "scattering/fiber_params.h"
#include "srbf/fit.h"

namespace hairshade {

// The default budget: relative L1 of the xu image against the reference over the hair. Its basis is the
// measurement in scripts/reports/environment_fit.md (xu's own error against the reference is 1.7% with
// exact lights; the fitted lights add to it).
constexpr double kDefaultLightBudget = 0.05;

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

struct LightCountTrial {
    int lights;
    double image_error; // relative L1 over the hair against the reference
    double fit_seconds;
};

struct LightCountChoice {
    int lights = 0;           // the smallest N tried within the budget (128 when none is)
    double image_error = 0.0; // its error
    std::vector<LightCountTrial> trials;
};

// Tries N = 1, 2, 4, ..., 128 on a small probe render (a procedural head, 96 x 72, the scene's fibre
// parameters) until the error is within `budget`. Fits go through the fit cache. Needs a current GL 4.3
// context. `progress` gets a line per trial.
LightCountChoice choose_light_count(const EnvironmentMap& map, const FiberParams& params, double budget,
                                    const SrbfFitOptions& fit_options,
                                    const std::function<void(const LightCountTrial&)>& progress = {},
                                    int reference_directions = 6144);

} // namespace hairshade
