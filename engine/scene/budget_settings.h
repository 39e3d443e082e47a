// render.error_budget, the scene key of the error budget (scene/error_budget.h): its table entry and its reading.
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

#include "render/setting_spec.h"

namespace hairshade {

// A render key kept apart from RenderSettings: the renderer never sees it; `render`, the Python module and the
// editor run the probe it asks for and render what that chose.
struct BudgetSettings {
    // relative L1 over the hair that the cheapest configuration may differ from the full one (the scene's);
    // 0: the full configuration, no probe
    float error_budget = 0.0f;
};

// The table of the key (render.error_budget), listed by `hairshade settings` after the render keys.
const std::vector<SettingSpec<BudgetSettings>>& budget_settings_spec();

// The scene's render.error_budget (0 when absent); InputError "render.error_budget must ..." for a value out of
// [0, 1], NaN, or not a number.
float error_budget_of(const nlohmann::json& scene);

} // namespace hairshade
