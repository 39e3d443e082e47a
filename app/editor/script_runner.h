// Runs a Script in the real window: one action a frame, after the editor's background work and the last edit's frame.
#pragma once
#include <chrono>
#include <optional>
#include <utility>
#include <string>

#include "budget_control.h"
#include "editor.h"
#include "script.h"

namespace hairshade {

// What an action may ask of the window loop rather than of the editor.
struct LoopRequests {
    bool show_panel = true;
    std::optional<std::string> window_screenshot;   // the whole window, read back after this frame is drawn
    std::optional<std::pair<int, int>> window_size; // a new window size (width, height), set before the next frame
};

class ScriptRunner {
public:
    explicit ScriptRunner(Script script) : script_(std::move(script)) {}

    // Once a frame, before the viewport renders: runs the next action when the editor is idle (no job,
    // no frame to render, no frames left to wait). Throws InputError naming the action when it fails.
    void step(Editor& editor, LoopRequests& loop, const ProgressFn& progress);
    // Every action done and its frame shown.
    bool finished(const Editor& editor) const;
    size_t done() const { return next_; }
    size_t total() const { return script_.actions.size(); }

private:
    void run(const ScriptAction& a, Editor& editor, LoopRequests& loop, const ProgressFn& progress);
    Script script_;
    size_t next_ = 0;
    long wait_frames_ = 0;
    std::chrono::steady_clock::time_point wait_until_{};
    BudgetControl budget_; // the "budget" action's, run to its end within the action
};

} // namespace hairshade
