// Marks the loaded GL driver libraries RTLD_NODELETE in sanitizer builds (see the header).
#include "gpu/sanitizer_driver_pins.h"

#if defined(__SANITIZE_ADDRESS__)
#define HAIRSHADE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HAIRSHADE_ASAN 1
#endif
#endif

#ifdef HAIRSHADE_ASAN
#include <dlfcn.h>
#include <link.h>

#include <cstring>
#endif

namespace hairshade {

#ifdef HAIRSHADE_ASAN
namespace {

// The libraries that Mesa and glvnd load at run time (dlopen) and may unload again.
bool is_driver_library(const char* path) {
    static const char* const parts[] = {"_dri.so", "mesa",   "gallium", "libLLVM",
                                        "glapi",   "libGLX", "libEGL",  "libGLdispatch"};
    for (const char* part : parts)
        if (std::strstr(path, part)) return true;
    return false;
}

int pin(dl_phdr_info* info, size_t, void*) {
    const char* path = info->dlpi_name;
    // RTLD_NOLOAD | RTLD_NODELETE on a loaded library adds the flag without loading anything (dlopen(3));
    // the handle's extra reference is never released either.
    if (path && *path && is_driver_library(path)) dlopen(path, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
    return 0;
}

} // namespace

void pin_gl_drivers_for_leak_reports() { dl_iterate_phdr(pin, nullptr); }
#else
void pin_gl_drivers_for_leak_reports() {}
#endif

} // namespace hairshade
