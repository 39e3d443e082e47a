// render.error_budget (issue 16 §2): the cheapest configuration of a scene whose probe render stays within a
// relative L1 budget of the scene's full configuration, found by one probe (render/choose_lights.h's).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "render/render_settings.h"
#include "scene/scene.h"

namespace hairshade {

// The knobs the budget turns: what a configuration is.
struct BudgetKnobs {
    int lights = 0; // SRBF lights (refitted to the scene's map, or the studio preset's)
    ShadingMethod method = ShadingMethod::Xu;
    int quadrature_intervals = 4; // m (the seed variant's; the improved variant has none)
    int max_shades = 4;
    float lod_min_width_px = 0.0f; // at the scene's size
    glm::vec3 lobe_gains{1.0f};    // R, TT, TRT
    bool multiple_scattering = false;
    int shadow_resolution = 0; // shadows.resolution (0: auto)
};

// What the steps need to know of the scene: whether its lights can be refitted, the full configuration's
// fibre width on screen at the scene's size (the level of detail engages below its threshold), the density
// resolution that shadows.resolution 0 gives, and the variant (m matters to the seed variant only).
struct BudgetFacts {
    bool lights_adjustable = false;
    float fibre_width_px = 0.0f;
    bool shadows = false;
    int auto_shadow_resolution = 0;
    XuVariant variant = XuVariant::Improved;
};

// One alternative of a step: its name as printed ("lights 4"), the frame cost it leaves as a fraction of the
// frame's before it (measured: error_budget.cpp's table), and how it changes the knobs (false: it does not
// apply to this scene, or changes nothing).
// An alternative that changes which strands cover the pixels' samples (the level of detail) is judged against
// the budget plus the probe's noise floor: with fibres far below a pixel, the full configuration's own pixels are
// a sampling of sub-pixel coverage, and another equally valid sampling differs from it by that much. It must stay
// within both floors, per pixel and over 4 x 4 blocks, so that a systematic change (a loss of density) that the
// pixels' noise would hide still shows in the blocks, where the noise averages.
struct BudgetAlternative {
    std::string label;
    double cost_factor = 1.0;
    std::function<bool(const BudgetFacts&, BudgetKnobs&)> apply;
    bool changes_visibility = false;
};

// A step of the search: alternatives of one knob, the most reduced first; the first within the budget is kept.
struct BudgetStep {
    std::string knob;
    std::vector<BudgetAlternative> alternatives;
};

// Whether any of the step's alternatives changes visibility (it needs the noise floor, and comes last).
bool changes_visibility(const BudgetStep& s);

// The steps in cost order: the knob whose best alternative saves most first, from the committed cost table
// (scripts/reports/error_budget_costs.md, measured by scripts/error_budget_costs.py on llvmpipe), except that the
// level of detail comes last: once it is kept, every later trial would carry its sampling noise. The chart of
// issue 16 §1 (scripts/reports/speed_accuracy.csv) can replace this order: the search takes any list.
std::vector<BudgetStep> default_budget_steps();

struct BudgetTrial {
    std::string label; // "full", or the alternative's
    BudgetKnobs knobs;
    double error = 0.0;         // relative L1 over the probe's hair (and head) against the full configuration
    double block_error = 0.0;   // the same over the means of 4 x 4 pixel blocks of the probe
    double probe_ms = 0.0;      // the probe render's wall time, self-shadowing update included
    double relative_cost = 1.0; // the cost table's estimate of the full-size frame against the full one's
    double allowance = 0.0;     // what `error` may reach: the budget, plus the noise floor where visibility changes
    // what `block_error` may reach where visibility changes: the budget plus the blocks' noise floor (else infinite)
    double block_allowance = 0.0;
    bool accepted = false;
};

struct BudgetChoice {
    double budget = 0.0;
    BudgetKnobs full, chosen;
    double error = 0.0;     // the chosen configuration's probe error against the full one
    double allowance = 0.0; // what that error was allowed: the budget, or the budget + noise floor
    // the full configuration against itself seen from a camera panned by a few fibre widths (a fraction of a
    // pixel): the pixels' sampling noise of sub-pixel fibres, measured when the level of detail is tried (< 0: not)
    double noise_floor = -1.0;
    double block_noise_floor = -1.0; // the same over the means of 4 x 4 pixel blocks
    double relative_cost = 1.0;      // its estimated frame cost against the full configuration's
    double reference_error = -1;     // the full configuration's probe error against the reference (< 0: none)
    double probe_seconds = 0.0;      // the whole probe: reference, full render, trials, refits
    int probe_width = 0, probe_height = 0;
    std::vector<BudgetTrial> trials;

    // The scene keys that turn the full configuration into the chosen one ("render.method=table",
    // "lights.count=8", "render.lobe_gains=[1,0,0]"), for apply_override or the editor's set; empty when
    // the full configuration is chosen.
    std::vector<std::string> assignments() const;
    std::string summary() const; // one line: what was chosen, the probe's error and time
};

// The budget's search, a trial at a time (the editor steps it between UI frames; choose_within_budget runs it
// to the end). The probe: the scene's own hair, head, camera, fibre and shadows at `probe_width` (its aspect
// kept), background off; the reference once (`reference_directions`, 0: none), the full configuration once,
// then each step's alternatives on top of what was kept, each one probe render against the full one. Lights
// are refitted through the fit cache (`lights_json`: the scene's lights part, for the fit's seed and width).
// Needs a current GL 4.3 context from construction to the last step.
class BudgetSearch {
public:
    BudgetSearch(const Scene& scene, const nlohmann::json& lights_json, double budget,
                 std::vector<BudgetStep> steps = default_budget_steps(), int probe_width = 96,
                 int reference_directions = 384);
    ~BudgetSearch();
    bool done() const;
    // One probe render: the reference, the full configuration, or the next applicable alternative. Returns
    // the trial it made (null for the reference, the noise floor's render, or when done).
    const BudgetTrial* step();
    int renders_done() const;
    int renders_total() const; // an upper bound: every applicable alternative tried
    const BudgetChoice& choice() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The error budget of a scene: render.error_budget (0: the full configuration, no probe). The knobs of
// `scene` as a BudgetKnobs.
BudgetKnobs knobs_of(const Scene& scene);

// Runs the search to its end; `progress` gets a line a trial (kProgressLine). Budget 0 returns the full
// configuration without a probe.
BudgetChoice choose_within_budget(const Scene& scene, const nlohmann::json& lights_json, double budget,
                                  const ProgressFn& progress = {});

// "within budget E" line of a trial, as the progress prints it.
std::string budget_trial_line(const BudgetTrial& t, double budget);

} // namespace hairshade
