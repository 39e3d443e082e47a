// Engine-internal constructors of the headless contexts that create_headless_context chooses between.
#pragma once
#include <memory>
#include <string>

#include "gpu/gl_context.h"

namespace hairshade {

// An EGL context of GL >= 4.3 core, made current: the device platform (each device in turn), then Mesa's
// surfaceless platform. nullptr when none works; why_not then lists each attempt
// ("egl-device: ...; egl-surfaceless: ...").
std::unique_ptr<GlContext> create_egl_context(std::string& why_not);

// An OSMesa context of GL >= 4.3 core, made current; nullptr with why_not ("osmesa: ...") when it fails.
std::unique_ptr<GlContext> create_osmesa_context(std::string& why_not);

} // namespace hairshade
