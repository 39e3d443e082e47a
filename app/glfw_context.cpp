// The GLFW window context: GLFW start-up with its errors collected, a 4.3 core window, glad loaded from it.
#include "glfw_context.h"

#define GLFW_INCLUDE_NONE // glad, not GL/gl.h, declares the GL functions
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <vector>

#include "gpu/sanitizer_driver_pins.h"
#include "input_error.h"

namespace hairshade {

namespace {

std::vector<std::string>& glfw_errors() {
    static std::vector<std::string> errors;
    return errors;
}

void collect_glfw_error(int code, const char* description) {
    glfw_errors().push_back(std::string(description ? description : "unknown") + " (GLFW error " +
                            std::to_string(code) + ")");
}

// GLFW's messages since the last call, joined; "" when there were none.
std::string take_glfw_errors() {
    std::string joined;
    for (const std::string& error : glfw_errors()) joined += (joined.empty() ? "" : "; ") + error;
    glfw_errors().clear();
    return joined;
}

[[noreturn]] void fail(const std::string& what) {
    const std::string errors = take_glfw_errors();
    throw InputError(what + (errors.empty() ? "" : ": " + errors));
}

bool has_display() {
    for (const char* variable : {"DISPLAY", "WAYLAND_DISPLAY"}) {
        const char* value = std::getenv(variable);
        if (value && *value) return true;
    }
    return false;
}

// GLFW stays initialised while any GlfwContext lives; glfwTerminate would destroy every window.
int live_contexts = 0;

void start_glfw() {
    if (live_contexts > 0) return;
    if (!has_display()) throw InputError("no display for a window (DISPLAY is not set); use --backend egl or osmesa");
    glfwSetErrorCallback(collect_glfw_error);
    if (!glfwInit()) fail("GLFW cannot start");
}

void stop_glfw_if_unused() {
    if (live_contexts == 0) glfwTerminate();
}

void* glfw_get_proc(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

void release_current_glfw_context() {
    if (live_contexts > 0) glfwMakeContextCurrent(nullptr);
}

const GlLibrary glfw_library{glfw_get_proc, release_current_glfw_context};

GLFWwindow* open_43_core_window(int width, int height, bool visible, const std::string& title) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    GLFWwindow* window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    pin_gl_drivers_for_leak_reports(); // before a failure's glfwTerminate can unload the driver
    if (!window) fail("GLFW cannot open a window with an OpenGL 4.3 core context");
    return window;
}

} // namespace

GlfwContext::GlfwContext(GLFWwindow* window) : window_(window) { ++live_contexts; }

GlfwContext::~GlfwContext() {
    if (glfwGetCurrentContext() == window_) glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(window_);
    --live_contexts;
    stop_glfw_if_unused();
}

void GlfwContext::make_current() {
    prepare_to_bind(glfw_library);
    glfwMakeContextCurrent(window_);
    use_gl_functions_from(glfw_get_proc);
}

void GlfwContext::load_and_check() { info_ = load_gl_and_check(glfw_get_proc, "glfw"); }

std::unique_ptr<GlfwContext> create_glfw_context(int width, int height, bool visible, const std::string& title) {
    start_glfw();
    GLFWwindow* window = nullptr;
    try {
        window = open_43_core_window(width, height, visible, title);
    } catch (...) {
        stop_glfw_if_unused();
        throw;
    }
    auto context = std::make_unique<GlfwContext>(window);
    prepare_to_bind(glfw_library);
    glfwMakeContextCurrent(window);
    context->load_and_check();
    return context;
}

} // namespace hairshade
