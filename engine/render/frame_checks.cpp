// check_settings: the settings valid (validate) and the inputs their method and shadows need uploaded.
#include "render/frame_checks.h"

#include <string>

#include "input_error.h"

namespace hairshade {

void check_settings(const RenderSettings& s, const FrameInputs& in) {
    validate(s); // the settings' own ranges and combinations (render_settings_spec)
    if (s.method == ShadingMethod::Reference && in.direction_count == 0)
        throw InputError("the reference method needs the environment's directions");
    if (s.shadows && !in.has_shadowing)
        throw InputError("self-shadowing is on but no transmittance has been computed for this hair");
    if (s.shadows && shades_srbf_lights(s.method) && in.shadow_lights != in.light_count)
        throw InputError("the self-shadowing transmittance was computed for " + std::to_string(in.shadow_lights) +
                         " lights, but " + std::to_string(in.light_count) +
                         " are set: recompute it when the lights change");
}

} // namespace hairshade
