// The editor's error budget (render.error_budget): the probe search over the view as it is, a probe render a
// step, and its choice applied through the editor's public actions (scene keys, the lobes' switches).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "editor.h"
#include "scene/error_budget.h"

namespace hairshade {

class BudgetControl {
public:
    // Starts a search for the view as the editor shows it now (its live fibre, lobes, settings, shadows, camera,
    // paint; the probe 96 pixels wide). 0 gives back the configuration the last choice replaced. InputError for
    // a budget outside [0, 1] or a method the budget does not choose among (the reference).
    void start(Editor& editor, double budget);
    bool running() const { return bool(search_); }
    // One probe render; the last applies the choice (a note in the editor's messages says what it chose).
    void step(Editor& editor);
    void run_to_end(Editor& editor, double budget); // start, then every step (scripts)
    std::string line() const;                       // the search's progress, or the last choice's summary
    double fraction_done() const;

private:
    void apply(Editor& editor, const BudgetChoice& c);
    static void apply_assignment(Editor& editor, const std::string& a);
    std::unique_ptr<BudgetSearch> search_;
    std::vector<std::string> undo_; // the scene keys that give back the configuration before the choice
    std::string summary_;
    double budget_ = 0.0;
};

} // namespace hairshade
