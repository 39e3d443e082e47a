// Dear ImGui on the GLFW window: context, style, the GLFW and OpenGL 3 backends, and frame begin/end.
#pragma once

struct GLFWwindow;

namespace hairshade {

class ImGuiSession {
public:
    // The window's context must be current. Writes no imgui.ini.
    explicit ImGuiSession(GLFWwindow* window);
    ~ImGuiSession();
    ImGuiSession(const ImGuiSession&) = delete;
    ImGuiSession& operator=(const ImGuiSession&) = delete;

    void begin_frame();
    // Builds the draw data and draws it into the window's back buffer (framebuffer 0, cleared first).
    void end_frame(int framebuffer_width, int framebuffer_height);
};

} // namespace hairshade
