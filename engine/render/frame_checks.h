// The checks of a frame's settings against what the renderer holds, before any pass runs.
#pragma once
#include <cstddef>

#include "render/render_settings.h"

namespace hairshade {

// What the renderer holds that the settings must agree with.
struct FrameInputs {
    size_t light_count = 0, direction_count = 0;
    bool has_shadowing = false;
    size_t shadow_lights = 0; // the lights the transmittance was computed for
};

// Throws InputError naming the first problem: sizes and ranges, a method or view without its inputs.
void check_settings(const RenderSettings& s, const FrameInputs& in);

} // namespace hairshade
