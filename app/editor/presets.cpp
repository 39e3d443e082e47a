// Preset JSON: writing, reading with every key checked, atomic files.
#include "presets.h"

#include <cmath>
#include <set>

#include <filesystem>

#include "hair/melanin.h"
#include "hair/point_modifiers.h"
#include "input_error.h"
#include "io/atomic_file.h"
#include "scene/params_json.h"
#include "scene/scene.h"

namespace hairshade {

namespace {

const std::set<std::string> kPresetKeys = {"hairshade_preset", "description", "params",   "melanin",
                                           "lobe_gains",       "lobe_on",     "exposure", "paint"};

// what the melanin sliders show: two decimals
double slider_rounded(double v) { return std::round(v * 100.0) / 100.0; }

nlohmann::json melanin_json(const FiberParams& p) {
    Melanin m = melanin_from_sigma_a(p.sigma_a);
    return {{"eumelanin", slider_rounded(m.eumelanin)}, {"pheomelanin", slider_rounded(m.pheomelanin)}};
}

} // namespace

nlohmann::json preset_to_json(const Appearance& a) {
    return {{"hairshade_preset", 1},
            {"params", params_to_json(a.params)},
            {"melanin", melanin_json(a.params)},
            {"lobe_gains", {a.lobe_gains.x, a.lobe_gains.y, a.lobe_gains.z}},
            {"lobe_on", {a.lobe_on[0], a.lobe_on[1], a.lobe_on[2]}},
            {"exposure", a.exposure}};
}

Appearance preset_from_json(const nlohmann::json& j, const Appearance& base, const std::string& where) {
    if (!j.is_object()) throw InputError(where + ": a preset is a JSON object");
    for (const auto& item : j.items())
        if (!kPresetKeys.count(item.key()))
            throw InputError(where + ": unknown key '" + item.key() +
                             "' (known: description, exposure, hairshade_preset, lobe_gains, lobe_on, melanin, paint, "
                             "params)");
    if (!j.contains("params")) throw InputError(where + ": no \"params\" object");
    Appearance a = base;
    a.params = params_from_json(j["params"], where + ".params");
    if (j.contains("melanin")) {
        const auto& m = j["melanin"];
        Melanin mel;
        if (!m.is_object() || !m.contains("eumelanin") || !m.contains("pheomelanin") || !m["eumelanin"].is_number() ||
            !m["pheomelanin"].is_number() || !(m["eumelanin"].get<double>() >= 0.0) ||
            !(m["pheomelanin"].get<double>() >= 0.0) || !std::isfinite(m["eumelanin"].get<double>()) ||
            !std::isfinite(m["pheomelanin"].get<double>()))
            throw InputError(where + ".melanin must be {\"eumelanin\": e, \"pheomelanin\": p}, both >= 0");
        mel.eumelanin = m["eumelanin"].get<double>(), mel.pheomelanin = m["pheomelanin"].get<double>();
        if (!j["params"].is_object() || !j["params"].contains("sigma_a")) {
            a.params.sigma_a = sigma_a_from_melanin(mel);
            validate(a.params);
        }
    }
    if (j.contains("paint") && !j["paint"].is_null() && !j["paint"].is_string())
        throw InputError(where + ".paint must be a paint file name or null");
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

std::string paint_path_of(const std::string& preset_path) {
    return (std::filesystem::path(preset_path).replace_extension(".paint")).string();
}

void save_preset(const std::string& path, const Appearance& a, size_t strands) {
    nlohmann::json j = preset_to_json(a);
    if (strands > 0 && a.paint) {
        bool painted = false;
        for (const glm::vec4& m : *a.paint) painted = painted || m != glm::vec4(1.0f);
        if (painted) { // the paint first, so that a preset never names a paint file not yet complete
            save_paint_file(paint_path_of(path), *a.paint, strands);
            j["paint"] = std::filesystem::path(paint_path_of(path)).filename().string();
        } else {
            j["paint"] = nullptr;
        }
    }
    write_file_atomically(path, j.dump(2) + "\n", "preset");
}

Appearance load_preset(const std::string& path, const Appearance& base, const StrandSet* hair) {
    nlohmann::json j = read_json_file(path, "preset");
    Appearance a = preset_from_json(j, base, "preset " + path);
    if (hair && j.contains("paint")) {
        if (j["paint"].is_null()) {
            a.paint = initial_paint({}, hair->points.size());
        } else {
            std::filesystem::path p = j["paint"].get<std::string>();
            if (p.is_relative()) p = std::filesystem::path(path).parent_path() / p;
            std::vector<glm::vec4> paint = load_paint_file(p.string(), *hair);
            a.paint = initial_paint(paint, hair->points.size());
        }
    }
    return a;
}

} // namespace hairshade
