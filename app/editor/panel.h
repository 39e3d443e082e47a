// The ImGui panel: every control of the editor, in collapsible sections; heavy actions are queued for the loop.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "budget_control.h"
#include "editor.h"
#include "hair_options.h"
#include "hair/melanin.h"

namespace hairshade {

// Work the panel asks for that must run outside the ImGui frame (it renders, or reads files).
using PanelCommand = std::function<void()>;

class Panel {
public:
    static constexpr float kWidth = 390.0f;

    explicit Panel(Editor& editor);
    // Draws the panel at the window's left (height: the window's less the status line). Cheap edits go to
    // the editor at once; file and render work goes to `commands`.
    void draw(float window_height, float status_height, std::vector<PanelCommand>& commands,
              const ProgressFn& progress);
    // The error budget's search (the Rendering section's control, and the scene's render.error_budget when the
    // window opens it): the window steps it a probe render a loop iteration, outside the ImGui frame, whether
    // the panel is shown or not. Errors go to the messages.
    void start_budget(double budget);
    bool budget_running() const { return budget_.running(); }
    void step_budget() { budget_.step(editor_); }

private:
    void fibre_section();
    void lobes_and_views_section();
    void rendering_section();
    void budget_control(); // the error budget and its Choose button, in the Rendering section
    void settings_checkbox(const char* label, bool RenderSettings::*key); // a render setting's switch, re-rendered
    void lights_section(std::vector<PanelCommand>& commands);
    void hair_section(std::vector<PanelCommand>& commands);
    void hair_options_controls(bool from_file);
    void paint_section();
    void files_section(std::vector<PanelCommand>& commands, const ProgressFn& progress);
    void messages_section();
    void edit(const std::function<void(Appearance&)>& change); // a live appearance edit, errors to messages
    void guarded(const std::function<void()>& action);         // an action whose errors go to messages

    Editor& editor_;
    Melanin melanin_;
    bool melanin_synced_ = false;
    float dye_[3] = {0.0f, 0.0f, 0.0f}; // the dye the melanin control adds
    int light_count_ = 0;
    float budget_percent_ = 5.0f; // the Rendering section's error budget, in percent
    BudgetControl budget_;        // its search, a probe render a loop iteration while it runs
    float rotation_ = 0.0f;
    std::string env_path_, hair_path_, preset_path_ = "preset.json", screenshot_path_ = "screenshot.png";
    int screenshot_size_[2] = {1280, 960};
    int style_ = 0, strands_ = 2000, segments_ = 27;
    HairOptions hair_options_; // seating (files) and children, applied on Load, Generate or Apply
    Melanin brush_melanin_{3.0, 0.0};
};

} // namespace hairshade
