// Backend names, glad loading with the GL 4.3 core check, and the headless backend choice (EGL, then OSMesa).
#include "gpu/gl_context.h"

#include <glad/gl.h>

#include <string>
#include <vector>

#include "gpu/headless_contexts.h"
#include "gpu/sanitizer_driver_pins.h"
#include "input_error.h"

namespace hairshade {

namespace {

struct BackendNameEntry {
    Backend backend;
    const char* name;
};

constexpr BackendNameEntry backend_names[] = {
    {Backend::Auto, "auto"}, {Backend::Egl, "egl"}, {Backend::OSMesa, "osmesa"}, {Backend::Glfw, "glfw"}};

std::string valid_backend_list() {
    std::string list;
    for (const BackendNameEntry& entry : backend_names) list += (list.empty() ? "" : ", ") + std::string(entry.name);
    return list;
}

// The loader that glad's function pointers currently come from; nullptr before the first load.
void* (*glad_loader)(const char*) = nullptr;

// The library whose context was bound last; empty before the first bind.
GlLibrary bound_library{nullptr, nullptr};

struct GetProc {
    void* (*function)(const char*);
};

GLADapiproc look_up_through(void* get_proc, const char* name) {
    return reinterpret_cast<GLADapiproc>(static_cast<GetProc*>(get_proc)->function(name));
}

// Loads glad through get_proc; returns glad's version code (0 when no context answers glGetString).
int load_glad(void* (*get_proc)(const char*)) {
    GetProc loader{get_proc};
    const int version = gladLoadGLUserPtr(look_up_through, &loader);
    glad_loader = version != 0 ? get_proc : nullptr;
    return version;
}

std::string gl_string(GLenum name) {
    const GLubyte* text = glGetString(name);
    return text ? reinterpret_cast<const char*>(text) : "";
}

GLint gl_integer(GLenum name) {
    GLint value = 0;
    glGetIntegerv(name, &value);
    return value;
}

bool reports_core_profile(const GlInfo& info) {
    const bool has_profile_mask = info.major > 3 || (info.major == 3 && info.minor >= 2);
    return has_profile_mask && (gl_integer(GL_CONTEXT_PROFILE_MASK) & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
}

GlInfo read_identity(int glad_version) {
    GlInfo info;
    info.version = gl_string(GL_VERSION);
    info.renderer = gl_string(GL_RENDERER);
    info.vendor = gl_string(GL_VENDOR);
    info.major = GLAD_VERSION_MAJOR(glad_version);
    info.minor = GLAD_VERSION_MINOR(glad_version);
    info.core_profile = reports_core_profile(info);
    return info;
}

bool is_43_core(const GlInfo& info) {
    return info.core_profile && (info.major > 4 || (info.major == 4 && info.minor >= 3));
}

// Mesa's GL_VERSION names the profile itself ("3.3 (Compatibility Profile) Mesa ..."); others may not.
std::string profile_note(const GlInfo& info) {
    if (info.core_profile || info.version.find("Profile") != std::string::npos) return "";
    return " (not a core profile)";
}

void read_limits(GlInfo& info) {
    info.max_samples = gl_integer(GL_MAX_SAMPLES);
    info.max_3d_texture_size = gl_integer(GL_MAX_3D_TEXTURE_SIZE);
    GLint64 ssbo_block_size = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &ssbo_block_size);
    info.max_ssbo_block_size = ssbo_block_size;
    GLint timer_bits = 0;
    glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &timer_bits);
    info.timer_queries = timer_bits > 0;
    while (glGetError() != GL_NO_ERROR) {}
}

std::unique_ptr<GlContext> first_headless_context(Backend backend) {
    std::vector<std::string> failures;
    auto attempt = [&failures](std::unique_ptr<GlContext> (*create)(std::string&)) {
        std::string why_not;
        std::unique_ptr<GlContext> context = create(why_not);
        if (!context) failures.push_back(why_not);
        return context;
    };
    if (backend == Backend::Auto || backend == Backend::Egl)
        if (auto context = attempt(create_egl_context)) return context;
    if (backend == Backend::Auto || backend == Backend::OSMesa)
        if (auto context = attempt(create_osmesa_context)) return context;
    std::string list;
    for (const std::string& failure : failures) list += (list.empty() ? "" : "; ") + failure;
    throw InputError("no usable OpenGL 4.3 context: " + list);
}

} // namespace

Backend parse_backend(const std::string& name) {
    for (const BackendNameEntry& entry : backend_names)
        if (name == entry.name) return entry.backend;
    throw InputError("unknown OpenGL backend '" + name + "'; valid backends: " + valid_backend_list());
}

const char* backend_name(Backend b) {
    for (const BackendNameEntry& entry : backend_names)
        if (b == entry.backend) return entry.name;
    return "unknown";
}

GlInfo load_gl_and_check(void* (*get_proc)(const char*), const std::string& context_kind) {
    pin_gl_drivers_for_leak_reports();
    const int glad_version = load_glad(get_proc);
    if (glad_version == 0)
        throw InputError("cannot load OpenGL functions from the " + context_kind +
                         " context (glGetString(GL_VERSION) gave nothing)");
    GlInfo info = read_identity(glad_version);
    if (!is_43_core(info))
        throw InputError("OpenGL 4.3 core profile is required; the " + context_kind + " context gives " + info.version +
                         profile_note(info) + " (" + info.renderer + ")");
    read_limits(info);
    return info;
}

void use_gl_functions_from(void* (*get_proc)(const char*)) {
    if (get_proc == glad_loader) return;
    if (load_glad(get_proc) == 0)
        throw InputError("cannot reload OpenGL functions: the context made current does not answer glGetString");
}

void prepare_to_bind(const GlLibrary& library) {
    if (bound_library.get_proc && bound_library.get_proc != library.get_proc) {
        bound_library.release_current();
        library.release_current();
    }
    bound_library = library;
}

std::unique_ptr<GlContext> create_headless_context(Backend backend) {
    if (backend == Backend::Glfw) throw InputError("glfw is a window backend; the headless ones are egl and osmesa");
    return first_headless_context(backend);
}

} // namespace hairshade
