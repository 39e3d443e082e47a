// The shadows keys' table (shadows.*) and their validation.
#include "render/self_shadowing.h"

namespace hairshade {

const std::vector<SettingSpec<ShadowOptions>>& shadow_settings_spec() {
    using O = ShadowOptions;
    static const std::vector<SettingSpec<O>> specs = {
        {"enabled", &O::enabled, any_value(), "",
         "self-shadowing: the effective transmittance of each light through the hair (Ren et al. 2010)"},
        {"extinction", &O::extinction, closed(0, 100), "", "sigma of T = exp(-sigma tau), tau the density crossed", 0,
         4},
        {"resolution", &O::resolution, SettingRange{8, 512, false, false, "auto"}, "voxels",
         "density voxels along the hair's longest side"},
        {"lobe_samples", &O::lobe_samples, closed(1, 6), "",
         "cones a wide light's effective transmittance averages exp over (1: one, exp of the lobe's mean depth)"},
    };
    return specs;
}

void validate(const ShadowOptions& o) { check_ranges(o, shadow_settings_spec(), "shadows"); }

} // namespace hairshade
