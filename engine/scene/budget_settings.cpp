// render.error_budget's table entry and its reading from a scene.
#include "scene/budget_settings.h"

#include "scene/settings_json.h"

namespace hairshade {

const std::vector<SettingSpec<BudgetSettings>>& budget_settings_spec() {
    using B = BudgetSettings;
    static const std::vector<SettingSpec<B>> specs = {
        {"error_budget", &B::error_budget, SettingRange{0, 1, false, false, "the full configuration"}, "",
         "relative L1 over the hair (0.05 = 5%) that the cheapest configuration found by a probe render may differ "
         "from the scene's own, the full one: lights, method, shades, m, level of detail, lobes, multiple "
         "scattering, shadow grid (render, the editor, the Python module; scene/error_budget.h)",
         0, 0.2},
    };
    return specs;
}

float error_budget_of(const nlohmann::json& scene) {
    BudgetSettings b;
    if (scene.is_object() && scene.contains("render") && scene["render"].is_object())
        settings_from_json(scene["render"], budget_settings_spec(), "render", b);
    check_ranges(b, budget_settings_spec(), "render");
    return b.error_budget;
}

} // namespace hairshade
