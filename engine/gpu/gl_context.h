// One interface over the OpenGL contexts hairshade renders in: EGL and OSMesa (headless), GLFW (a window, in app/).
#pragma once
#include <memory>
#include <string>

namespace hairshade {

enum class Backend { Auto, Egl, OSMesa, Glfw };

// "auto", "egl", "osmesa", "glfw" <-> Backend; parse_backend throws InputError on anything else.
Backend parse_backend(const std::string& name);
const char* backend_name(Backend b);

// What the current context reports after glad has loaded it.
struct GlInfo {
    std::string version;  // GL_VERSION
    std::string renderer; // GL_RENDERER
    std::string vendor;   // GL_VENDOR
    int major = 0, minor = 0;
    bool core_profile = false;
    bool timer_queries = false; // GL_TIME_ELAPSED queries usable (GL_QUERY_COUNTER_BITS > 0)
    int max_samples = 0;        // GL_MAX_SAMPLES
    int max_3d_texture_size = 0;
    long long max_ssbo_block_size = 0;
};

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual void make_current() = 0;
    // "egl-device", "egl-surfaceless", "osmesa", "glfw": which path actually gave the context.
    virtual std::string kind() const = 0;
    const GlInfo& info() const { return info_; }

protected:
    GlInfo info_;
};

// Loads every GL function through glad from the current context (get_proc is the platform's
// GetProcAddress), fills GlInfo and checks for GL >= 4.3 core. Throws InputError saying what was found
// ("OpenGL 4.3 core is required; the EGL surfaceless context gives 3.1 Mesa ..."), so a missing
// capability exits 2.
GlInfo load_gl_and_check(void* (*get_proc)(const char*), const std::string& context_kind);

// A GL library that contexts come from (EGL, OSMesa, GLX through GLFW): its GetProcAddress, and how to
// leave none of its contexts current on this thread.
struct GlLibrary {
    void* (*get_proc)(const char*);
    void (*release_current)();
};

// Every context calls this before binding itself (creation and make_current). When a context of another
// library was bound last, it releases the current contexts of both libraries: glvnd refuses eglMakeCurrent
// while a GLX context is current, and Mesa's EGL and GLX skip rebinding a context they still count as
// current although OSMesa has bound its own since (the three share Mesa's dispatch).
void prepare_to_bind(const GlLibrary& library);

// Every context's make_current() calls this after binding itself: points glad's (process-wide) GL function
// pointers at get_proc's library again unless get_proc loaded them last.
void use_gl_functions_from(void* (*get_proc)(const char*));

// A headless context of at least GL 4.3 core, made current. Auto tries EGL (device platform, then
// Mesa's surfaceless platform), then OSMesa, and never opens a window; Glfw is not headless and is
// rejected here (app/ creates it). Throws InputError listing each attempt and why it failed when no
// backend gives a usable context. Rendering goes to framebuffer objects; the context has no
// default framebuffer worth drawing into.
std::unique_ptr<GlContext> create_headless_context(Backend backend);

} // namespace hairshade
