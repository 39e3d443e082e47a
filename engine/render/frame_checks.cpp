// check_settings: ranges of the settings and the inputs their method, view and shadows need.
#include "render/frame_checks.h"

#include <string>

#include "input_error.h"

namespace hairshade {

void check_settings(const RenderSettings& s, const FrameInputs& in) {
    if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
        throw InputError("image size must be 1 .. 16384 on each side (got " + std::to_string(s.width) + "x" +
                         std::to_string(s.height) + ")");
    if (s.quadrature_intervals < 2 || s.quadrature_intervals > 8)
        throw InputError("quadrature_intervals must be 2 .. 8 (got " + std::to_string(s.quadrature_intervals) + ")");
    if (s.method == ShadingMethod::Reference && in.direction_count == 0)
        throw InputError("the reference method needs the environment's directions");
    if (s.shadows && !in.has_shadowing)
        throw InputError("self-shadowing is on but no transmittance has been computed for this hair");
    if (s.shadows && s.method == ShadingMethod::Xu && in.shadow_lights != in.light_count)
        throw InputError("the self-shadowing transmittance was computed for " + std::to_string(in.shadow_lights) +
                         " lights, but " + std::to_string(in.light_count) +
                         " are set: recompute it when the lights change");
    if (s.view == RenderView::Transmittance && !s.shadows)
        throw InputError("the transmittance view needs self-shadowing on (shadows.enabled)");
    if (s.method == ShadingMethod::Reference && s.path == ShadingPath::Forward && !s.depth_prepass)
        throw InputError("the reference method sums passes and needs the depth pre-pass");
}

} // namespace hairshade
