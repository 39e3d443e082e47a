// Preset JSON: writing, reading with every key checked, atomic files.
#include "presets.h"

#include <cmath>
#include <set>

#include "input_error.h"
#include "io/atomic_file.h"
#include "scene/params_json.h"
#include "scene/scene.h"

namespace hairshade {

namespace {

const std::set<std::string> kPresetKeys = {"hairshade_preset", "description", "params",
                                           "lobe_gains",       "lobe_on",     "exposure"};

} // namespace

nlohmann::json preset_to_json(const Appearance& a) {
    return {{"hairshade_preset", 1},
            {"params", params_to_json(a.params)},
            {"lobe_gains", {a.lobe_gains.x, a.lobe_gains.y, a.lobe_gains.z}},
            {"lobe_on", {a.lobe_on[0], a.lobe_on[1], a.lobe_on[2]}},
            {"exposure", a.exposure}};
}

Appearance preset_from_json(const nlohmann::json& j, const Appearance& base, const std::string& where) {
    if (!j.is_object()) throw InputError(where + ": a preset is a JSON object");
    for (const auto& item : j.items())
        if (!kPresetKeys.count(item.key()))
            throw InputError(where + ": unknown key '" + item.key() +
                             "' (known: description, exposure, hairshade_preset, lobe_gains, lobe_on, params)");
    if (!j.contains("params")) throw InputError(where + ": no \"params\" object");
    Appearance a = base;
    a.params = params_from_json(j["params"], where + ".params");
    if (j.contains("lobe_gains")) {
        const auto& g = j["lobe_gains"];
        if (!g.is_array() || g.size() != 3) throw InputError(where + ".lobe_gains must be [R, TT, TRT]");
        for (int k = 0; k < 3; ++k) {
            if (!g[k].is_number() || !std::isfinite(g[k].get<double>()) || g[k].get<double>() < 0.0 ||
                g[k].get<double>() > 100.0)
                throw InputError(where + ".lobe_gains must be three numbers within 0 .. 100");
            a.lobe_gains[k] = g[k].get<float>();
        }
    }
    if (j.contains("lobe_on")) {
        const auto& on = j["lobe_on"];
        if (!on.is_array() || on.size() != 3) throw InputError(where + ".lobe_on must be [R, TT, TRT] of true/false");
        for (int k = 0; k < 3; ++k) {
            if (!on[k].is_boolean()) throw InputError(where + ".lobe_on must be three of true/false");
            a.lobe_on[size_t(k)] = on[k].get<bool>();
        }
    }
    if (j.contains("exposure")) {
        if (!j["exposure"].is_number()) throw InputError(where + ".exposure must be a number of stops");
        a.exposure = j["exposure"].get<float>();
        check_setting(render_settings_spec(), "exposure", where, a.exposure);
    }
    return a;
}

void save_preset(const std::string& path, const Appearance& a) {
    write_file_atomically(path, preset_to_json(a).dump(2) + "\n", "preset");
}

Appearance load_preset(const std::string& path, const Appearance& base) {
    return preset_from_json(read_json_file(path, "preset"), base, "preset " + path);
}

} // namespace hairshade
