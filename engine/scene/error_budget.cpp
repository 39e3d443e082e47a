// The error budget's search: the probe of render/choose_lights.h over the scene itself, the steps in cost
// order from the measured cost table, and the choice as scene keys.
#include "scene/error_budget.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "fit/fit_cache.h"
#include "hair/density_volume.h"
#include "input_error.h"
#include "render/choose_lights.h"
#include "scene/scene_upload.h"
#include "srbf/srbf_lights.h"

namespace hairshade {

namespace {

// The cost table: the default scene's frame at 320 x 240 on llvmpipe with one knob changed, as a fraction of
// its full frame (the fastest of 3 runs, 1 where it measured above; scripts/error_budget_costs.py ->
// scripts/reports/error_budget_costs.md, on a heavily loaded machine: indicative). A configuration's estimate is
// the product of its changes' fractions (the knobs taken as independent). The shadow grid saves self-shadowing
// time, not frame time (1 here): it is tried last.
constexpr float kLodFibresBelowPx = 0.5f; // level of detail: only while the strands it draws are thinner than this

struct MeasuredCost {
    const char* label;
    double fraction;
};
constexpr MeasuredCost kCostTable[] = {
    {"method table", 0.50},
    {"lights N/4", 0.75},
    {"lights N/2", 1.00},
    {"shades 1", 0.72},
    {"shades 2", 0.90},
    {"lobe TRT off", 1.00},
    {"lobe TT off", 1.00},
    {"lobe R off", 0.95},
    {"multiple scattering off", 0.91},
    {"level of detail 1/4", 0.64},
    {"level of detail 1/2", 0.88},
    {"m 2", 0.50},
    {"m 3", 0.57},
    {"shadow grid 32", 1.00},
    {"shadow grid 48", 1.00},
};

double measured_fraction(const std::string& label) {
    for (const MeasuredCost& c : kCostTable)
        if (label == c.label) return c.fraction;
    throw std::logic_error("no measured cost for budget step '" + label + "'");
}

BudgetAlternative alternative(const std::string& label, std::function<bool(const BudgetFacts&, BudgetKnobs&)> f) {
    return {label, measured_fraction(label), std::move(f)};
}

BudgetStep lobe_step(const char* name, int lobe) {
    return {std::string("lobe ") + name,
            {alternative(std::string("lobe ") + name + " off", [lobe](const BudgetFacts&, BudgetKnobs& k) {
                if (k.lobe_gains[lobe] == 0.0f) return false;
                k.lobe_gains[lobe] = 0.0f;
                // all three off shows nothing: never a choice
                return k.lobe_gains != glm::vec3(0.0f);
            })}};
}

BudgetAlternative light_fraction(const char* label, int divisor) {
    return alternative(label, [divisor](const BudgetFacts& f, BudgetKnobs& k) {
        int n = k.lights / divisor;
        if (!f.lights_adjustable || n < 2) return false;
        k.lights = n;
        return true;
    });
}

BudgetAlternative shades(const char* label, int n) {
    return alternative(label, [n](const BudgetFacts&, BudgetKnobs& k) {
        if (k.max_shades <= n) return false;
        k.max_shades = n;
        return true;
    });
}

// The level of detail drawing `fraction` of the strands at the scene's size: its threshold that many fibre widths.
// Only where the strands it draws, widened by 1 / fraction, stay thinner than half a pixel at the scene's size:
// there each sample still sees one strand of many, as in the full configuration, and the probe (smaller than the
// scene) can judge it; wider, they would show as coarser strands at full size that the probe cannot see.
BudgetAlternative level_of_detail(const char* label, float fraction) {
    BudgetAlternative a = alternative(label, [fraction](const BudgetFacts& f, BudgetKnobs& k) {
        if (k.lod_min_width_px > 0.0f || !(f.fibre_width_px > 0.0f && f.fibre_width_px / fraction < kLodFibresBelowPx))
            return false;
        k.lod_min_width_px = std::min(16.0f, f.fibre_width_px / fraction);
        return true;
    });
    a.changes_visibility = true;
    return a;
}

BudgetAlternative quadrature(const char* label, int m) {
    return alternative(label, [m](const BudgetFacts& f, BudgetKnobs& k) {
        if (f.variant != XuVariant::Seed || k.quadrature_intervals <= m) return false;
        k.quadrature_intervals = m;
        return true;
    });
}

BudgetAlternative shadow_grid(const char* label, int resolution) {
    return alternative(label, [resolution](const BudgetFacts& f, BudgetKnobs& k) {
        int now = k.shadow_resolution ? k.shadow_resolution : f.auto_shadow_resolution;
        if (!f.shadows || now <= resolution) return false;
        k.shadow_resolution = resolution;
        return true;
    });
}

double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

std::string gains_text(const glm::vec3& g) {
    return "[" + number_text(g.x) + "," + number_text(g.y) + "," + number_text(g.z) + "]";
}

} // namespace

bool changes_visibility(const BudgetStep& s) {
    return std::any_of(s.alternatives.begin(), s.alternatives.end(),
                       [](const BudgetAlternative& a) { return a.changes_visibility; });
}

std::vector<BudgetStep> default_budget_steps() {
    std::vector<BudgetStep> steps = {
        {"method",
         {alternative("method table",
                      [](const BudgetFacts&, BudgetKnobs& k) {
                          if (k.method != ShadingMethod::Xu) return false;
                          k.method = ShadingMethod::Table;
                          return true;
                      })}},
        {"lights", {light_fraction("lights N/4", 4), light_fraction("lights N/2", 2)}},
        {"shades", {shades("shades 1", 1), shades("shades 2", 2)}},
        lobe_step("TRT", 2),
        lobe_step("TT", 1),
        lobe_step("R", 0),
        {"multiple scattering",
         {alternative("multiple scattering off",
                      [](const BudgetFacts&, BudgetKnobs& k) {
                          if (!k.multiple_scattering) return false;
                          k.multiple_scattering = false;
                          return true;
                      })}},
        {"level of detail",
         {level_of_detail("level of detail 1/4", 0.25f), level_of_detail("level of detail 1/2", 0.5f)}},
        {"m", {quadrature("m 2", 2), quadrature("m 3", 3)}},
        {"shadow grid", {shadow_grid("shadow grid 32", 32), shadow_grid("shadow grid 48", 48)}},
    };
    // the cost order: the step whose best alternative leaves the smallest fraction of the frame first
    auto best = [](const BudgetStep& s) {
        double b = 1.0;
        for (const BudgetAlternative& a : s.alternatives) b = std::min(b, a.cost_factor);
        return b;
    };
    std::stable_sort(steps.begin(), steps.end(),
                     [&](const BudgetStep& a, const BudgetStep& b) { return best(a) < best(b); });
    // the steps that change visibility last, in the same order among themselves
    std::stable_partition(steps.begin(), steps.end(), [](const BudgetStep& s) { return !changes_visibility(s); });
    return steps;
}

BudgetKnobs knobs_of(const Scene& scene) {
    BudgetKnobs k;
    k.lights = int(scene.lights.size());
    k.method = scene.render.method;
    k.quadrature_intervals = scene.render.quadrature_intervals;
    k.max_shades = scene.render.max_shades;
    k.lod_min_width_px = scene.render.lod_min_width_px;
    k.lobe_gains = scene.render.lobe_gains;
    k.multiple_scattering = scene.render.multiple_scattering;
    k.shadow_resolution = scene.shadows.resolution;
    return k;
}

std::vector<std::string> BudgetChoice::assignments() const {
    std::vector<std::string> a;
    const BudgetKnobs &f = full, &c = chosen;
    if (c.lights != f.lights) a.push_back("lights.count=" + std::to_string(c.lights));
    if (c.method != f.method) a.push_back(std::string("render.method=") + method_name(c.method));
    if (c.quadrature_intervals != f.quadrature_intervals)
        a.push_back("render.quadrature_intervals=" + std::to_string(c.quadrature_intervals));
    if (c.max_shades != f.max_shades) a.push_back("render.max_shades=" + std::to_string(c.max_shades));
    if (c.lod_min_width_px != f.lod_min_width_px)
        a.push_back("render.lod_min_width_px=" + number_text(c.lod_min_width_px));
    if (c.lobe_gains != f.lobe_gains) a.push_back("render.lobe_gains=" + gains_text(c.lobe_gains));
    if (c.multiple_scattering != f.multiple_scattering)
        a.push_back(std::string("shading.multiple_scattering=") + (c.multiple_scattering ? "true" : "false"));
    if (c.shadow_resolution != f.shadow_resolution)
        a.push_back("shadows.resolution=" + std::to_string(c.shadow_resolution));
    return a;
}

std::string BudgetChoice::summary() const {
    char head[256];
    if (trials.empty()) {
        std::snprintf(head, sizeof head, "budget %s: the full configuration (no probe)", number_text(budget).c_str());
        return head;
    }
    std::string what;
    for (const std::string& s : assignments()) what += (what.empty() ? "" : " ") + s;
    std::snprintf(head, sizeof head,
                  "budget %.1f%%: probe error %.2f%% against the full configuration, estimated frame cost %.0f%% of "
                  "the full one; probe %dx%d, %d renders in %.1f s",
                  100.0 * budget, 100.0 * error, 100.0 * relative_cost, probe_width, probe_height,
                  int(trials.size()) + (reference_error >= 0 ? 1 : 0), probe_seconds);
    std::string s = head;
    if (noise_floor >= 0) {
        char floor[200];
        std::snprintf(floor, sizeof floor,
                      "; noise floor %.2f%%, over 4x4 blocks %.2f%% (sub-pixel fibres: the full configuration against "
                      "itself panned by a fraction of a pixel)",
                      100.0 * noise_floor, 100.0 * block_noise_floor);
        s += floor;
    }
    if (reference_error >= 0) {
        char ref[96];
        std::snprintf(ref, sizeof ref, "; the full configuration is %.1f%% from the reference",
                      100.0 * reference_error);
        s += ref;
    }
    return s + "; chose " + (what.empty() ? std::string("the full configuration") : what);
}

std::string budget_trial_line(const BudgetTrial& t, double budget) {
    char allowed[80];
    if (t.label != "full" && std::isfinite(t.block_allowance))
        std::snprintf(allowed, sizeof allowed, "allowed %.1f%%, blocks %.1f%%", 100.0 * t.allowance,
                      100.0 * t.block_allowance);
    else
        std::snprintf(allowed, sizeof allowed, "budget %.1f%%", 100.0 * budget);
    char line[280];
    std::snprintf(line, sizeof line,
                  "%s%-24s probe error %6.2f%% (4x4 blocks %6.2f%%; %s), probe %6.0f ms, est. cost %3.0f%%%s",
                  kProgressLine, t.label.c_str(), 100.0 * t.error, 100.0 * t.block_error, allowed, t.probe_ms,
                  100.0 * t.relative_cost,
                  t.label == "full" ? ""
                  : t.accepted      ? "  kept"
                                    : "  over");
    return line;
}

struct BudgetSearch::Impl {
    // the scene's parts the probe needs
    RenderSettings render;
    ShadowOptions shadows;
    std::vector<SrbfLight> lights;
    std::shared_ptr<const EnvironmentMap> environment;
    bool preset = false;
    SrbfFitOptions fit;
    ProbeSubject subject;
    int reference_directions = 0;
    int scene_width = 1;

    std::vector<BudgetStep> steps;
    size_t step_index = 0, alternative_index = 0;
    BudgetFacts facts;
    BudgetChoice choice;
    std::unique_ptr<HairErrorProbe> probe;
    Image full_image;
    std::map<int, std::vector<SrbfLight>> fitted;
    std::chrono::steady_clock::time_point start;
    float probe_fibre_width_px = 0.0f; // the full configuration's, at the probe's size
    int renders = 0;
    bool full_done = false, finished = false;

    const std::vector<SrbfLight>& lights_for(int n) {
        if (n == int(lights.size())) return lights;
        auto it = fitted.find(n);
        if (it != fitted.end()) return it->second;
        if (preset) return fitted[n] = studio_lights(n);
        SrbfFitOptions o = fit;
        o.lights = n;
        return fitted[n] = fit_srbf_lights_cached(*environment, o, default_fit_cache_dir()).lights;
    }

    ProbeRender render_knobs(const BudgetKnobs& k, const Camera* camera = nullptr) {
        RenderSettings s = subject.settings;
        s.method = k.method;
        s.quadrature_intervals = k.quadrature_intervals;
        s.max_shades = k.max_shades;
        // the same strands drawn as at the scene's size: the threshold scales with the image
        s.lod_min_width_px = k.lod_min_width_px * float(s.width) / float(scene_width);
        s.lobe_gains = k.lobe_gains;
        s.multiple_scattering = k.multiple_scattering;
        ShadowOptions sh = shadows;
        sh.resolution = k.shadow_resolution;
        ++renders;
        return probe->render(s, lights_for(k.lights), sh, camera);
    }

    // The noise floor: the full configuration from a camera panned by three fibre widths (at most a quarter
    // pixel) along both axes, so that the sub-pixel fibres land on other samples while resolved edges move by
    // much less than a pixel.
    void measure_noise_floor() {
        float shift = std::min(0.25f, 3.0f * probe_fibre_width_px);
        Camera panned = panned_by_pixels(subject.camera, glm::vec2(shift), float(subject.settings.height));
        ProbeRender r = render_knobs(choice.full, &panned);
        choice.noise_floor = relative_difference(r.image, full_image).l1;
        choice.block_noise_floor = relative_difference(block_average(r.image, 4), block_average(full_image, 4)).l1;
    }

    double cost_of(const std::vector<const BudgetAlternative*>& kept) const {
        double c = 1.0;
        for (const BudgetAlternative* a : kept) c *= a->cost_factor;
        return c;
    }
    std::vector<const BudgetAlternative*> kept;

    // the next alternative that applies on top of what was kept, or null
    const BudgetAlternative* next_alternative(BudgetKnobs& candidate) {
        for (; step_index < steps.size(); ++step_index, alternative_index = 0) {
            const BudgetStep& s = steps[step_index];
            for (; alternative_index < s.alternatives.size(); ++alternative_index) {
                candidate = choice.chosen;
                if (s.alternatives[alternative_index].apply(facts, candidate))
                    return &s.alternatives[alternative_index++];
            }
        }
        return nullptr;
    }
};

BudgetSearch::BudgetSearch(const Scene& scene, const nlohmann::json& lights_json, double budget,
                           std::vector<BudgetStep> steps, int probe_width, int reference_count)
    : impl_(std::make_unique<Impl>()) {
    Impl& p = *impl_;
    if (!(budget >= 0.0 && budget <= 1.0)) throw InputError("the error budget must be in [0, 1]");
    if (!shades_srbf_lights(scene.render.method))
        throw InputError(std::string("render.error_budget chooses among the SRBF methods (xu, table); render.method "
                                     "is ") +
                         method_name(scene.render.method));
    p.render = scene.render;
    p.shadows = scene.shadows;
    p.lights = scene.lights;
    p.environment = scene.environment;
    p.preset = !scene.environment && lights_json.contains("preset") && !lights_json.contains("srbf") &&
               !lights_json.contains("file");
    p.fit.seed = lights_json.value("seed", p.fit.seed);
    p.fit.fit_width = lights_json.value("fit_width", p.fit.fit_width);
    p.steps = std::move(steps);
    p.reference_directions = reference_count;
    p.scene_width = scene.render.width;
    p.choice.budget = p.choice.allowance = budget;
    p.choice.full = p.choice.chosen = knobs_of(scene);

    ProbeSubject& s = p.subject;
    s.hair = scene.hair;
    s.head = scene.head;
    s.camera = scene.camera;
    s.params = scene.params;
    s.shadows = scene.shadows;
    s.settings = scene.render;
    s.settings.width = std::min(probe_width, scene.render.width);
    s.settings.height =
        std::max(1, int(std::lround(double(s.settings.width) * scene.render.height / scene.render.width)));
    s.settings.background = false; // the hair (and head) alone
    s.settings.view = RenderView::Shaded;
    s.settings.time_passes = false;
    if (reference_count > 0) s.reference_directions = hairshade::reference_directions(scene, reference_count);
    p.choice.probe_width = s.settings.width, p.choice.probe_height = s.settings.height;

    p.facts.lights_adjustable = bool(scene.environment) || p.preset;
    p.facts.shadows = scene.shadows.enabled;
    p.facts.auto_shadow_resolution = scene.shadows.enabled ? auto_density_resolution(scene.hair) : 0;
    p.facts.variant = scene.render.xu_variant;
    p.finished = budget == 0.0; // the full configuration, no probe
}

BudgetSearch::~BudgetSearch() = default;

bool BudgetSearch::done() const { return impl_->finished; }
int BudgetSearch::renders_done() const { return impl_->renders; }

int BudgetSearch::renders_total() const {
    const Impl& p = *impl_;
    int n = (p.reference_directions > 0 ? 1 : 0) + 1;
    for (const BudgetStep& s : p.steps) n += int(s.alternatives.size());
    // the noise floor's render, once
    return n + (std::any_of(p.steps.begin(), p.steps.end(), changes_visibility) ? 1 : 0);
}

const BudgetChoice& BudgetSearch::choice() const { return impl_->choice; }

const BudgetTrial* BudgetSearch::step() {
    Impl& p = *impl_;
    if (p.finished) return nullptr;
    if (!p.probe) { // the probe: the reference render, once
        p.start = std::chrono::steady_clock::now();
        p.probe = std::make_unique<HairErrorProbe>(p.subject, p.lights);
        if (p.reference_directions > 0) {
            ++p.renders;
            return nullptr;
        }
    }
    if (!p.full_done) {
        ProbeRender r = p.render_knobs(p.choice.full);
        p.full_image = r.image;
        p.full_done = true;
        // the fibre's width at the scene's size
        p.probe_fibre_width_px = r.stats.fibre_width_px;
        p.facts.fibre_width_px = r.stats.fibre_width_px * float(p.scene_width) / float(p.subject.settings.width);
        if (!p.probe->reference().pixels.empty())
            p.choice.reference_error = relative_difference(r.image, p.probe->reference()).l1;
        BudgetTrial full;
        full.label = "full", full.knobs = p.choice.full, full.probe_ms = r.ms, full.accepted = true;
        full.allowance = p.choice.budget;
        p.choice.trials.push_back(full);
        p.choice.probe_seconds = ms_since(p.start) / 1000.0;
        return &p.choice.trials.back();
    }
    BudgetKnobs candidate;
    const BudgetAlternative* a = p.next_alternative(candidate);
    if (!a) {
        p.finished = true;
        p.probe.reset();
        return nullptr;
    }
    if (a->changes_visibility && p.choice.noise_floor < 0.0) {
        p.measure_noise_floor();
        --p.alternative_index; // the alternative itself is the next step's render
        p.choice.probe_seconds = ms_since(p.start) / 1000.0;
        return nullptr;
    }
    ProbeRender r = p.render_knobs(candidate);
    BudgetTrial t;
    t.label = a->label;
    t.knobs = candidate;
    t.error = relative_difference(r.image, p.full_image).l1;
    t.block_error = relative_difference(block_average(r.image, 4), block_average(p.full_image, 4)).l1;
    t.probe_ms = r.ms;
    std::vector<const BudgetAlternative*> with = p.kept;
    with.push_back(a);
    t.relative_cost = p.cost_of(with);
    t.allowance = p.choice.budget + (a->changes_visibility ? p.choice.noise_floor : 0.0);
    // a shading change leaves every sample's strand as it was: the budget bounds its per-pixel error alone
    t.block_allowance =
        a->changes_visibility ? p.choice.budget + p.choice.block_noise_floor : std::numeric_limits<double>::infinity();
    t.accepted = t.error <= t.allowance && t.block_error <= t.block_allowance;
    if (t.accepted) {
        p.kept = with;
        p.choice.chosen = candidate;
        p.choice.error = t.error;
        p.choice.allowance = t.allowance;
        p.choice.relative_cost = t.relative_cost;
        // the step's other (less reduced) alternatives are not needed
        ++p.step_index, p.alternative_index = 0;
    }
    p.choice.trials.push_back(t);
    p.choice.probe_seconds = ms_since(p.start) / 1000.0;
    return &p.choice.trials.back();
}

BudgetChoice choose_within_budget(const Scene& scene, const nlohmann::json& lights_json, double budget,
                                  const ProgressFn& progress) {
    BudgetSearch search(scene, lights_json, budget);
    while (!search.done()) {
        const BudgetTrial* t = search.step();
        if (t && progress) progress(budget_trial_line(*t, budget), 1.0);
    }
    return search.choice();
}

} // namespace hairshade
