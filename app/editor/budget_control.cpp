// The editor's error budget: the probe search a render at a time, and its choice applied as scene keys.
#include "budget_control.h"

#include <cstdio>
#include <utility>

#include "hair/point_modifiers.h"
#include "input_error.h"

namespace hairshade {

void BudgetControl::start(Editor& editor, double budget) {
    if (!(budget >= 0.0 && budget <= 1.0))
        throw InputError("the error budget must be a relative L1 in [0, 1] (0.05 = 5%)");
    search_.reset();
    budget_ = budget;
    if (budget == 0.0) { // back to the configuration the last choice replaced
        std::vector<std::string> back = std::move(undo_);
        undo_.clear();
        for (const std::string& a : back) apply_assignment(editor, a);
        summary_ = "budget 0: the full configuration";
        editor.note(summary_);
        return;
    }
    // the scene as the viewport shows it now
    const Appearance& live = editor.appearance();
    Scene s = editor.scene();
    s.params = live.params;
    s.render = editor.settings();
    s.render.width = std::max(1, int(float(editor.viewport().width) * editor.viewport_scale()));
    s.render.height = std::max(1, int(float(editor.viewport().height) * editor.viewport_scale()));
    s.render.lobe_gains = live.effective_lobe_gains();
    s.render.view = RenderView::Shaded;
    s.shadows = editor.shadows();
    s.camera = editor.camera();
    if (live.modifiers && live.modifiers->size() == s.hair.strand_count()) s.hair.modifiers = *live.modifiers;
    if (live.paint) s.hair.point_modifiers = combine_point_modifiers(editor.scene().hair_gradient, *live.paint);
    nlohmann::json lights = nlohmann::json::object();
    search_ = std::make_unique<BudgetSearch>(s, lights, budget);
    editor.note("error budget " + number_text(budget) + ": probing the view (at most " +
                std::to_string(search_->renders_total()) + " probe renders, one a UI frame)");
}

std::string BudgetControl::line() const {
    if (!search_) return summary_;
    char line[96];
    std::snprintf(line, sizeof line, "error budget %.1f%%: probe render %d of at most %d", 100.0 * budget_,
                  search_->renders_done(), search_->renders_total());
    return line;
}

double BudgetControl::fraction_done() const {
    return search_ ? double(search_->renders_done()) / double(search_->renders_total()) : 1.0;
}

void BudgetControl::step(Editor& editor) {
    if (!search_) return;
    try {
        const BudgetTrial* t = search_->step();
        if (t)
            std::fprintf(stderr, "%s\n",
                         budget_trial_line(*t, budget_).substr(std::string(kProgressLine).size()).c_str());
        if (!search_->done()) return;
        BudgetChoice c = search_->choice();
        search_.reset();
        apply(editor, c);
    } catch (const std::exception& e) {
        search_.reset();
        editor.note(std::string("error budget failed: ") + e.what() + "; the configuration stays");
    }
}

void BudgetControl::run_to_end(Editor& editor, double budget) {
    start(editor, budget);
    while (search_) step(editor);
}

void BudgetControl::apply_assignment(Editor& editor, const std::string& a) {
    const std::string gains = "render.lobe_gains=";
    if (a.rfind(gains, 0) == 0) { // the lobes are the appearance's switches (undoable)
        nlohmann::json g = nlohmann::json::parse(a.substr(gains.size()));
        Appearance next = editor.appearance();
        for (size_t i = 0; i < 3; ++i) next.lobe_on[i] = g[i].get<float>() > 0.0f;
        editor.edit_appearance(next);
        editor.commit_edit();
        return;
    }
    editor.set(a);
}

void BudgetControl::apply(Editor& editor, const BudgetChoice& c) {
    BudgetChoice back = c; // what gives the configuration before back: the choice read the other way round
    std::swap(back.full, back.chosen);
    undo_ = back.assignments();
    for (const std::string& a : c.assignments()) apply_assignment(editor, a);
    summary_ = c.summary();
    editor.note(summary_);
}

} // namespace hairshade
