// The editor's window loop: events, queued actions and the script, background work, the viewport's render
// (with a progress overlay and Cancel during long ones), the panel, the status line, window screenshots.
#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "editor.h"
#include "imgui_session.h"
#include "panel.h"
#include "script_runner.h"
#include "viewport_input.h"

struct GLFWwindow;

namespace hairshade {

class EditorWindow {
public:
    // `script` may be null (interactive). The window's context must be current.
    EditorWindow(GLFWwindow* window, Editor& editor, ScriptRunner* script);
    // Until the window closes (0) or the script ends (0) or fails (2, message on stderr).
    int run();

private:
    void update_viewport_rect();
    void run_commands();
    void render_viewport(double budget_ms);
    bool input_changed(); // the cursor, a mouse button, a key or the window's size since the last call
    void draw_ui();
    void draw_viewport_image();
    void draw_status_line();
    void draw_brush_circle(); // paint mode: the brush's radius (and where its falloff begins) around the mouse
    void show_progress(const std::string& what, double fraction); // a whole frame with only the progress overlay
    void framebuffer_size(int& w, int& h) const;

    GLFWwindow* window_;
    Editor& editor_;
    ScriptRunner* script_;
    KeyPresses keys_; // before imgui_: its GLFW backend chains to this key callback
    ImGuiSession imgui_;
    Panel panel_;
    ViewportInput input_;
    LoopRequests requests_;
    std::vector<PanelCommand> commands_;
    ProgressFn progress_;
    bool cancel_requested_ = false;
    bool in_progress_frame_ = false;
    int script_error_ = 0;
    bool budget_on_open_ = false; // the scene's render.error_budget waits for the scene's background work
    static constexpr float kStatusHeight = 26.0f;
    static constexpr int kRedrawMs = 250;
    std::chrono::steady_clock::time_point last_draw_{};
    uint64_t drawn_uploads_ = 0;
    double cursor_x_ = 0, cursor_y_ = 0;
    int buttons_ = 0, width_ = 0, height_ = 0;
};

} // namespace hairshade
