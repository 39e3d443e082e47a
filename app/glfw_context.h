// The GLFW window context (a hidden one for `render --backend glfw`, a visible one for the editor); app/ only.
#pragma once
#include <memory>
#include <string>

#include "gpu/gl_context.h"

struct GLFWwindow;

namespace hairshade {

class GlfwContext final : public GlContext {
public:
    // Use create_glfw_context; the window must already exist and be current.
    explicit GlfwContext(GLFWwindow* window);
    ~GlfwContext() override;
    GlfwContext(const GlfwContext&) = delete;
    GlfwContext& operator=(const GlfwContext&) = delete;

    void make_current() override;
    std::string kind() const override { return "glfw"; }
    GLFWwindow* window() const { return window_; }

private:
    friend std::unique_ptr<GlfwContext> create_glfw_context(int, int, bool, const std::string&);
    void load_and_check();

    GLFWwindow* window_;
};

// A GL >= 4.3 core (forward-compatible) context in a window of width x height, shown when visible, made
// current. Throws InputError when there is no display or GLFW/GL cannot give such a context.
std::unique_ptr<GlfwContext> create_glfw_context(int width, int height, bool visible, const std::string& title);

} // namespace hairshade
