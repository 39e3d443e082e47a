// Presets: an Appearance's parameters, melanin, lobe switches and gains, exposure and paint as a JSON file and a paint file beside it (written atomically).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "appearance.h"
#include "hair/strands.h"

namespace hairshade {

// {"hairshade_preset": 1, "params": {DESIGN §3 keys}, "melanin": {"eumelanin": e, "pheomelanin": p},
//  "lobe_gains": [R, TT, TRT], "lobe_on": [b, b, b], "exposure": stops}. The melanin is the params' sigma_a's
// (melanin_from_sigma_a) rounded to the panel slider's two decimals, for reading; params.sigma_a rules, and
// a preset without params.sigma_a takes sigma_a from the melanin. The paint is save_preset's.
nlohmann::json preset_to_json(const Appearance& a);

// Applies a preset to `base` (whose modifiers it keeps): "params" is required (missing parameters take
// their defaults, as in a scene file), the rest optional. Throws InputError naming `where` and the problem.
Appearance preset_from_json(const nlohmann::json& j, const Appearance& base, const std::string& where);

// The paint file beside a preset: "p.json" -> "p.paint" (hair/point_modifiers.h's format).
std::string paint_path_of(const std::string& preset_path);

// Written atomically (engine/io/atomic_file.h); InputError naming the path when it cannot be. With `strands`
// (the hair's strand count) the paint goes too: the paint file first (atomically), then the preset naming it
// ("paint": "p.paint"), or "paint": null when nothing is painted (no file written).
void save_preset(const std::string& path, const Appearance& a, size_t strands = 0);
// Reads and checks a preset file; InputError for a missing file, bad JSON or a bad value, `base` untouched.
// With `hair`, "paint" is applied: its file (relative to the preset) read for that hair (InputError when it
// was painted on other strands), or null for unpainted; a preset without "paint" keeps base's paint.
Appearance load_preset(const std::string& path, const Appearance& base, const StrandSet* hair = nullptr);

} // namespace hairshade
