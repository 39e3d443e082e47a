// The editor's window loop: events, queued actions and the script, background work, the viewport's render
// (with a progress overlay and Cancel during long ones), the panel, the status line, window screenshots.
#pragma once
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
    void render_viewport();
    void draw_ui();
    void draw_viewport_image();
    void draw_status_line();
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
    static constexpr float kStatusHeight = 26.0f;
};

} // namespace hairshade
