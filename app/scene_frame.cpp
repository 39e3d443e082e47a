// A built scene's GL frame: the steps `hairshade render` and the Python module's Renderer take alike.
#include "scene_frame.h"

#include <filesystem>
#include <fstream>
#include <optional>

#include "fit/fit_cache.h"
#include "io/atomic_file.h"
#include "render/choose_lights.h"
#include "scene/budget_settings.h"
#include "scene/error_budget.h"
#include "scene/scene_upload.h"

namespace hairshade {

namespace {

// The budget's choices are cached as the fits are (in the fit cache's folder), keyed by the scene's JSON with its
// budget and by this version of the search: a second render of the same scene probes nothing. A map file
// changed under the same path is not seen (delete budget_*.json there).
constexpr const char* kBudgetCacheVersion =
    "budget-v4"; // v2: the level of detail last, against the noise floor; v3: the shadows calibrated (extinction 0.9,
                 // wide lights over three cones); v4: the improved variant's TT support (HS_TT_SUPPORT)

std::string budget_cache_path(const nlohmann::json& j) {
    return default_fit_cache_dir() + "/budget_" + text_cache_key(std::string(kBudgetCacheVersion) + j.dump()) + ".json";
}

std::optional<nlohmann::json> cached_choice(const std::string& path) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    nlohmann::json c = nlohmann::json::parse(in, nullptr, false);
    if (c.is_discarded() || !c.contains("assignments") || !c.contains("summary")) return std::nullopt;
    return c;
}

} // namespace

Scene build_scene_within_budget(nlohmann::json& j, const std::string& base_dir, const ProgressFn& fit_progress,
                                const ProgressFn& budget_progress, std::string* summary, const StrandSet* hair_arrays) {
    const float budget = error_budget_of(j);
    std::string line;
    if (j.contains("render") && j["render"].contains("error_budget") && budget == 0.0f)
        line = "budget 0: the full configuration (no probe)";
    // a choice cached for this very JSON (written only where the method shades SRBF lights): applied before
    // the one build
    const std::string cache = budget > 0.0f ? budget_cache_path(j) : std::string();
    if (std::optional<nlohmann::json> c = budget > 0.0f ? cached_choice(cache) : std::nullopt) {
        for (const std::string& a : (*c)["assignments"].get<std::vector<std::string>>()) apply_override(j, a);
        if (summary) *summary = (*c)["summary"].get<std::string>() + " (cached: " + cache + ")";
        return build_scene(j, base_dir, fit_progress, light_count_by_rendering(), hair_arrays);
    }
    Scene scene = build_scene(j, base_dir, fit_progress, light_count_by_rendering(), hair_arrays);
    if (budget > 0.0f && !shades_srbf_lights(scene.render.method)) {
        line = "budget: not applied (it chooses among the SRBF methods; the reference is exact)";
    } else if (budget > 0.0f) {
        BudgetChoice choice =
            choose_within_budget(scene, j.value("lights", nlohmann::json::object()), budget, budget_progress);
        std::vector<std::string> assignments = choice.assignments();
        line = choice.summary();
        try {
            std::filesystem::create_directories(default_fit_cache_dir());
            write_file_atomically(cache, nlohmann::json{{"assignments", assignments}, {"summary", line}}.dump(),
                                  "error budget cache");
        } catch (const std::exception&) { // a cache that cannot be written only costs the next probe
        }
        if (!assignments.empty()) {
            for (const std::string& a : assignments) apply_override(j, a);
            scene = build_scene(j, base_dir, fit_progress, light_count_by_rendering(), hair_arrays);
        }
    }
    if (summary) *summary = line;
    return scene;
}

FrameStats render_scene_frame(HairRenderer& renderer, SelfShadowing& shadowing, const Scene& scene,
                              const ProgressFn& shadow_progress, const ProgressFn& render_progress) {
    upload_scene(renderer, scene);
    if (scene.shadows.enabled) {
        shadowing.update(scene.hair, scene.lights, scene.shadows, shadow_progress, &scene.head);
        renderer.set_shadowing(&shadowing.volume(), &shadowing.grid(), scene.shadows.extinction);
    } else {
        renderer.set_shadowing(nullptr, nullptr, 0.0f);
    }
    return renderer.render(scene.camera, scene.render, render_progress);
}

} // namespace hairshade
