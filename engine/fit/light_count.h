// "Model no more than a scene needs": the types of the choice of how many SRBF lights a map is fitted with
// (lights.count "auto"). The choice renders (render/choose_lights.h), so it is a step the caller passes.
#pragma once
#include <functional>
#include <vector>

#include "fit/fit.h"
#include "scattering/fiber_params.h"

namespace hairshade {

// The default budget: relative L1 of the xu image against the reference over the hair. Its basis is the
// measurement in scripts/reports/environment_fit.md (xu's own error against the reference is 1.7% with
// exact lights; the fitted lights add to it).
constexpr double kDefaultLightBudget = 0.05;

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

using LightTrialFn = std::function<void(const LightCountTrial&)>;

// Chooses N for a map, the scene's fibre, an error budget and the fit's options, calling `trial` after
// each N tried. render/choose_lights.h's light_count_by_rendering() is the one the program uses.
using LightCountStep =
    std::function<LightCountChoice(const EnvironmentMap& map, const FiberParams& params, double budget,
                                   const SrbfFitOptions& fit_options, const LightTrialFn& trial)>;

} // namespace hairshade
