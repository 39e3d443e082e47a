// Mouse and keys over the viewport: orbit (left drag), pan (right or middle drag), zoom (wheel), F frames,
// P toggles painting (then left drag paints, right drag orbits), Ctrl+Z / Ctrl+Y undo and redo, Tab the panel.
#pragma once
#include <vector>

#include "editor.h"

struct GLFWwindow;

namespace hairshade {

// Key presses as GLFW reports them, kept until the next UI frame: Dear ImGui 1.86 samples key state once a
// frame, so a press and release between two frames (a quick Ctrl+Z) would be lost. Install it before
// ImGui's GLFW backend, which then chains to it.
class KeyPresses {
public:
    explicit KeyPresses(GLFWwindow* window);
    ~KeyPresses();
    struct Press {
        int key;
        int mods;
    };
    std::vector<Press> take(); // the presses since the last call
    bool pending() const;      // presses wait for take()
};

class ViewportInput {
public:
    // Once an ImGui frame, after NewFrame, with the key presses since the last frame. `panel_visible`
    // toggles with Tab.
    void handle(Editor& editor, bool& panel_visible, const std::vector<KeyPresses::Press>& keys);
    bool dragging() const { return button_ >= 0; }
    bool moving_camera() const { return button_ >= 0 && !painting_; }

private:
    int button_ = -1; // the mouse button of the drag in progress
    bool painting_ = false;
};

} // namespace hairshade
