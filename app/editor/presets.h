// Presets: an Appearance's parameters, lobe switches and gains, and exposure as a JSON file (written atomically).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "appearance.h"

namespace hairshade {

// {"hairshade_preset": 1, "params": {DESIGN §3 keys}, "lobe_gains": [R, TT, TRT], "lobe_on": [b, b, b],
//  "exposure": stops}. Painted modifiers are not part of a preset.
nlohmann::json preset_to_json(const Appearance& a);

// Applies a preset to `base` (whose modifiers it keeps): "params" is required (missing parameters take
// their defaults, as in a scene file), the rest optional. Throws InputError naming `where` and the problem.
Appearance preset_from_json(const nlohmann::json& j, const Appearance& base, const std::string& where);

// Written atomically (engine/io/atomic_file.h); InputError naming the path when it cannot be.
void save_preset(const std::string& path, const Appearance& a);
// Reads and checks a preset file; InputError for a missing file, bad JSON or a bad value, `base` untouched.
Appearance load_preset(const std::string& path, const Appearance& base);

} // namespace hairshade
