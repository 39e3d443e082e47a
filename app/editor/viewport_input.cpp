// ViewportInput: ImGui's mouse and key state turned into camera moves, strokes and shortcuts.
#include "viewport_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>

namespace hairshade {

namespace {

constexpr float kOrbitDegreesPerPixel = 0.35f;
constexpr float kZoomPerWheelStep = 1.12f;

bool inside(const ViewportRect& r, const ImVec2& p) {
    return p.x >= float(r.x) && p.y >= float(r.y) && p.x < float(r.x + r.width) && p.y < float(r.y + r.height);
}

template <class F>
void guarded(Editor& editor, F f) {
    try {
        f();
    } catch (const std::exception& e) {
        editor.note(e.what());
    }
}

std::vector<KeyPresses::Press>* pending_presses = nullptr;
GLFWkeyfun previous_key_callback = nullptr;

void on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
    if (pending_presses && (action == GLFW_PRESS || action == GLFW_REPEAT)) pending_presses->push_back({key, mods});
    if (previous_key_callback) previous_key_callback(window, key, scancode, action, mods);
}

} // namespace

KeyPresses::KeyPresses(GLFWwindow* window) {
    static std::vector<Press> presses;
    pending_presses = &presses;
    previous_key_callback = glfwSetKeyCallback(window, on_key);
}

KeyPresses::~KeyPresses() { pending_presses = nullptr; }

bool KeyPresses::pending() const { return pending_presses && !pending_presses->empty(); }

std::vector<KeyPresses::Press> KeyPresses::take() {
    std::vector<Press> out;
    if (pending_presses) out.swap(*pending_presses);
    return out;
}

void ViewportInput::handle(Editor& editor, bool& panel_visible, const std::vector<KeyPresses::Press>& keys) {
    ImGuiIO& io = ImGui::GetIO();
    const ViewportRect& r = editor.viewport();
    glm::vec2 mouse(io.MousePos.x, io.MousePos.y);

    // a drag starts on the viewport (not on the panel) and lasts until its button is released; the frame
    // it starts in moves nothing (the pointer may have jumped there since the last frame)
    bool started = false;
    if (button_ < 0 && !io.WantCaptureMouse && inside(r, io.MousePos)) {
        for (int b : {ImGuiMouseButton_Left, ImGuiMouseButton_Right, ImGuiMouseButton_Middle})
            if (ImGui::IsMouseClicked(b)) {
                button_ = b;
                started = true;
                painting_ = editor.paint_mode && b == ImGuiMouseButton_Left;
                if (painting_) guarded(editor, [&] { editor.begin_stroke(mouse); });
                break;
            }
    }
    if (button_ >= 0 && !started) {
        if (!ImGui::IsMouseDown(button_)) {
            if (painting_) editor.end_stroke();
            button_ = -1;
            painting_ = false;
        } else if (painting_) {
            if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)
                guarded(editor, [&] { editor.continue_stroke(mouse); });
        } else if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
            bool orbit = button_ == ImGuiMouseButton_Left || (editor.paint_mode && button_ == ImGuiMouseButton_Right);
            if (orbit)
                editor.orbit(-kOrbitDegreesPerPixel * io.MouseDelta.x, kOrbitDegreesPerPixel * io.MouseDelta.y);
            else
                editor.pan(io.MouseDelta.x, io.MouseDelta.y);
        }
    }
    if (!io.WantCaptureMouse && inside(r, io.MousePos) && io.MouseWheel != 0.0f)
        editor.zoom(std::pow(kZoomPerWheelStep, -io.MouseWheel));

    if (io.WantCaptureKeyboard) return; // typing into a field
    for (const KeyPresses::Press& k : keys) {
        bool ctrl = (k.mods & GLFW_MOD_CONTROL) != 0, shift = (k.mods & GLFW_MOD_SHIFT) != 0;
        if (ctrl && k.key == GLFW_KEY_Z)
            guarded(editor, [&] { shift ? editor.redo() : editor.undo(); });
        else if (ctrl && k.key == GLFW_KEY_Y)
            guarded(editor, [&] { editor.redo(); });
        else if (ctrl)
            continue;
        else if (k.key == GLFW_KEY_F)
            editor.frame_hair();
        else if (k.key == GLFW_KEY_P)
            editor.paint_mode = !editor.paint_mode;
        else if (k.key == GLFW_KEY_TAB)
            panel_visible = !panel_visible;
        else if (k.key == GLFW_KEY_ESCAPE)
            editor.cancel_refinement(); // at once: the refinement runs a short step a UI frame
    }
}

} // namespace hairshade
