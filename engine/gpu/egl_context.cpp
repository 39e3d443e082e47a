// The EGL headless context: the EGL device platform first, then Mesa's surfaceless platform; no surface.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <sstream>
#include <utility>
#include <vector>

#include "gpu/headless_contexts.h"
#include "gpu/sanitizer_driver_pins.h"
#include "input_error.h"

namespace hairshade {

namespace {

bool has_extension(const char* extension_list, const char* name) {
    if (!extension_list) return false;
    std::istringstream words(extension_list);
    std::string word;
    while (words >> word)
        if (word == name) return true;
    return false;
}

const char* egl_error_name(EGLint code) {
    switch (code) {
    case EGL_SUCCESS:
        return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
        return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
        return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
        return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
        return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
        return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
        return "EGL_CONTEXT_LOST";
    default:
        return "unknown EGL error";
    }
}

// Throws the reason an EGL call failed, with the error eglGetError reports.
[[noreturn]] void fail(const std::string& call) {
    throw InputError(call + " failed (" + egl_error_name(eglGetError()) + ")");
}

void* egl_get_proc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

void release_current_egl_context() {
    const EGLDisplay display = eglGetCurrentDisplay();
    if (display != EGL_NO_DISPLAY) eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

const GlLibrary egl_library{egl_get_proc, release_current_egl_context};

template <typename Function>
Function egl_extension_function(const char* name) {
    return reinterpret_cast<Function>(eglGetProcAddress(name));
}

const char* client_extensions() { return eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS); }

// eglGetPlatformDisplay hands out one EGLDisplay per (platform, device) and eglTerminate ends every
// context on it, so a display is terminated only when the last context using it goes.
class DisplayUsers {
public:
    static void add(EGLDisplay display) {
        std::lock_guard<std::mutex> lock(mutex());
        ++counts()[display];
    }
    static void remove(EGLDisplay display) {
        std::lock_guard<std::mutex> lock(mutex());
        auto it = counts().find(display);
        if (it == counts().end() || --it->second > 0) return;
        counts().erase(it);
        eglTerminate(display);
    }

private:
    static std::mutex& mutex() {
        static std::mutex m;
        return m;
    }
    static std::map<EGLDisplay, int>& counts() {
        static std::map<EGLDisplay, int> c;
        return c;
    }
};

// An initialised display, released (terminated when unused) unless a context takes it over.
class InitialisedDisplay {
public:
    explicit InitialisedDisplay(EGLDisplay display) : display_(display) {
        if (display == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT");
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display, &major, &minor)) fail("eglInitialize");
        pin_gl_drivers_for_leak_reports(); // the driver is loaded now, and stays so even if no context comes
        DisplayUsers::add(display);
        version_15_ = major > 1 || (major == 1 && minor >= 5);
    }
    ~InitialisedDisplay() {
        if (display_ != EGL_NO_DISPLAY) DisplayUsers::remove(display_);
    }
    InitialisedDisplay(const InitialisedDisplay&) = delete;
    InitialisedDisplay& operator=(const InitialisedDisplay&) = delete;

    EGLDisplay get() const { return display_; }
    bool has(const char* extension) const { return has_extension(eglQueryString(display_, EGL_EXTENSIONS), extension); }
    bool can_create_versioned_contexts() const { return version_15_ || has("EGL_KHR_create_context"); }
    EGLDisplay release() {
        EGLDisplay display = display_;
        display_ = EGL_NO_DISPLAY;
        return display;
    }

private:
    EGLDisplay display_;
    bool version_15_ = false;
};

class EglContext final : public GlContext {
public:
    EglContext(EGLDisplay display, EGLContext context, std::string kind)
        : display_(display), context_(context), kind_(std::move(kind)) {}
    ~EglContext() override {
        if (eglGetCurrentContext() == context_) release();
        eglDestroyContext(display_, context_);
        DisplayUsers::remove(display_);
    }
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    void bind() {
        prepare_to_bind(egl_library);
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) fail("eglMakeCurrent (no surface)");
    }
    void load_and_check() { info_ = load_gl_and_check(egl_get_proc, kind_); }
    void release() { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

    void make_current() override {
        bind();
        use_gl_functions_from(egl_get_proc);
    }
    std::string kind() const override { return kind_; }

private:
    EGLDisplay display_;
    EGLContext context_;
    std::string kind_;
};

EGLConfig config_for(const InitialisedDisplay& display) {
    if (display.has("EGL_KHR_no_config_context")) return EGL_NO_CONFIG_KHR;
    const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display.get(), wanted, &config, 1, &count)) fail("eglChooseConfig");
    if (count == 0) throw InputError("no EGL config renders OpenGL");
    return config;
}

EGLContext create_43_core_context(const InitialisedDisplay& display) {
    if (!display.has("EGL_KHR_surfaceless_context")) throw InputError("no EGL_KHR_surfaceless_context");
    if (!display.can_create_versioned_contexts()) throw InputError("EGL below 1.5 and no EGL_KHR_create_context");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display.get(), config_for(display), EGL_NO_CONTEXT, attributes);
    if (context == EGL_NO_CONTEXT) fail("eglCreateContext (OpenGL 4.3 core)");
    return context;
}

// A current, checked context on the display; throws InputError saying why not.
std::unique_ptr<GlContext> context_on(EGLDisplay raw_display, const std::string& kind) {
    InitialisedDisplay display(raw_display);
    EGLContext raw_context = create_43_core_context(display);
    auto context = std::make_unique<EglContext>(display.release(), raw_context, kind);
    context->bind();
    context->load_and_check();
    return context;
}

EGLDisplay platform_display(EGLenum platform, void* native_display) {
    if (!has_extension(client_extensions(), "EGL_EXT_platform_base")) throw InputError("no EGL_EXT_platform_base");
    auto get_platform_display = egl_extension_function<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (!get_platform_display) throw InputError("no eglGetPlatformDisplayEXT");
    return get_platform_display(platform, native_display, nullptr);
}

std::vector<EGLDeviceEXT> egl_devices() {
    const char* extensions = client_extensions();
    if (!has_extension(extensions, "EGL_EXT_device_enumeration") && !has_extension(extensions, "EGL_EXT_device_base"))
        throw InputError("no EGL_EXT_device_enumeration");
    if (!has_extension(extensions, "EGL_EXT_platform_device")) throw InputError("no EGL_EXT_platform_device");
    auto query_devices = egl_extension_function<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    if (!query_devices) throw InputError("no eglQueryDevicesEXT");
    EGLint count = 0;
    if (!query_devices(0, nullptr, &count)) fail("eglQueryDevicesEXT");
    if (count <= 0) throw InputError("no EGL devices");
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
    if (!query_devices(count, devices.data(), &count)) fail("eglQueryDevicesEXT");
    devices.resize(size_t(std::max(count, 0)));
    if (devices.empty()) throw InputError("no EGL devices");
    return devices;
}

// "device 0 (/dev/dri/renderD128)", "device 1 (software)": names a device in failure reasons.
std::string describe_device(EGLDeviceEXT device, size_t index) {
    std::string description = "device " + std::to_string(index);
    auto query_string = egl_extension_function<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    if (!query_string) return description;
    const char* extensions = query_string(device, EGL_EXTENSIONS);
    if (has_extension(extensions, "EGL_MESA_device_software")) return description + " (software)";
    if (has_extension(extensions, "EGL_EXT_device_drm"))
        if (const char* file = query_string(device, EGL_DRM_DEVICE_FILE_EXT)) return description + " (" + file + ")";
    return description;
}

std::unique_ptr<GlContext> device_platform_context(std::string& why_not) {
    std::vector<EGLDeviceEXT> devices;
    try {
        devices = egl_devices();
    } catch (const InputError& e) {
        why_not = std::string("egl-device: ") + e.what();
        return nullptr;
    }
    std::string device_failures;
    for (size_t i = 0; i < devices.size(); ++i) {
        try {
            return context_on(platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i]), "egl-device");
        } catch (const InputError& e) {
            device_failures += (device_failures.empty() ? "" : ", ") + describe_device(devices[i], i) + ": " + e.what();
        }
    }
    why_not = "egl-device: " + device_failures;
    return nullptr;
}

std::unique_ptr<GlContext> surfaceless_platform_context(std::string& why_not) {
    try {
        if (!has_extension(client_extensions(), "EGL_MESA_platform_surfaceless"))
            throw InputError("no EGL_MESA_platform_surfaceless");
        return context_on(platform_display(EGL_PLATFORM_SURFACELESS_MESA, nullptr), "egl-surfaceless");
    } catch (const InputError& e) {
        why_not = std::string("egl-surfaceless: ") + e.what();
        return nullptr;
    }
}

} // namespace

std::unique_ptr<GlContext> create_egl_context(std::string& why_not) {
    std::string device_failure, surfaceless_failure;
    if (auto context = device_platform_context(device_failure)) return context;
    if (auto context = surfaceless_platform_context(surfaceless_failure)) return context;
    why_not = device_failure + "; " + surfaceless_failure;
    return nullptr;
}

} // namespace hairshade
