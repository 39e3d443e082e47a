// Script files: JSON parsing and the checks of each action's options.
#include "script.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include "input_error.h"
#include "io/file_names.h"
#include "scene/scene.h"

namespace hairshade {

namespace {

using json = nlohmann::json;

bool is_number(const json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

bool numbers(const json& v, size_t n) {
    if (!v.is_array() || v.size() != n) return false;
    for (const json& x : v)
        if (!is_number(x)) return false;
    return true;
}

bool whole(const json& v, double lo = -1e300, double hi = 1e300) {
    return is_number(v) && v.get<double>() == std::floor(v.get<double>()) && v.get<double>() >= lo &&
           v.get<double>() <= hi;
}

bool has_extension(const json& v, std::initializer_list<const char*> extensions) {
    if (!v.is_string()) return false;
    const std::string ext = lower_extension(v.get<std::string>());
    for (const char* e : extensions)
        if (ext == e) return true;
    return false;
}

// The range of a render setting (render_settings_spec), which a script's value must keep too.
const SettingRange& render_range(const char* key) { return find_setting(render_settings_spec(), key)->range; }

bool within_render_range(const json& v, const char* key) {
    return is_number(v) && render_range(key).contains(v.get<double>());
}

struct ActionRule {
    std::set<std::string> options;                 // allowed keys besides the action's own
    std::function<std::string(const json&)> check; // "" when fine, else what is wrong
};

const std::map<std::string, ActionRule>& rules() {
    static const std::map<std::string, ActionRule> r = {
        {"set",
         {{},
          [](const json& a) {
              return a["set"].is_string() && a["set"].get<std::string>().find('=') != std::string::npos
                         ? ""
                         : "needs \"key=value\"";
          }}},
        {"orbit", {{}, [](const json& a) { return numbers(a["orbit"], 2) ? "" : "needs [yaw_deg, pitch_deg]"; }}},
        {"zoom",
         {{},
          [](const json& a) {
              return is_number(a["zoom"]) && a["zoom"].get<double>() > 0.0 ? "" : "needs a factor > 0";
          }}},
        {"pan", {{}, [](const json& a) { return numbers(a["pan"], 2) ? "" : "needs [dx, dy] in pixels"; }}},
        {"frame", {{}, [](const json& a) { return a["frame"].is_boolean() ? "" : "needs true"; }}},
        {"shadows", {{}, [](const json& a) { return a["shadows"].is_boolean() ? "" : "needs true or false"; }}},
        {"view",
         {{},
          [](const json& a) {
              static const std::set<std::string> views = {
                  "shaded", "R", "TT", "TRT", "transmittance", "error", "multiple scattering"};
              return a["view"].is_string() && views.count(a["view"].get<std::string>())
                         ? ""
                         : "needs shaded, R, TT, TRT, transmittance, error or multiple scattering";
          }}},
        {"method",
         {{},
          [](const json& a) {
              static const std::set<std::string> methods = {"xu", "table", "reference", "directional", "kajiya-kay"};
              return a["method"].is_string() && methods.count(a["method"].get<std::string>())
                         ? ""
                         : "needs \"xu\", \"table\", \"reference\", \"directional\" or \"kajiya-kay\"";
          }}},
        {"lobe",
         {{"on", "gain"},
          [](const json& a) {
              if (!(a["lobe"] == "R" || a["lobe"] == "TT" || a["lobe"] == "TRT"))
                  return "needs \"R\", \"TT\" or \"TRT\"";
              if (a.contains("on") && !a["on"].is_boolean()) return "\"on\" must be true or false";
              if (a.contains("gain") &&
                  !(is_number(a["gain"]) && a["gain"].get<double>() >= 0.0 && a["gain"].get<double>() <= 100.0))
                  return "\"gain\" must be 0 .. 100";
              if (!a.contains("on") && !a.contains("gain")) return "needs \"on\" or \"gain\"";
              return "";
          }}},
        {"exposure",
         {{},
          [](const json& a) {
              return within_render_range(a["exposure"], "exposure")
                         ? std::string()
                         : "needs stops within " + render_range("exposure").text("");
          }}},
        {"melanin",
         {{"dye"},
          [](const json& a) {
              if (a.contains("dye") && !numbers(a["dye"], 3)) return "\"dye\" must be [r, g, b] absorptions";
              return numbers(a["melanin"], 2) && a["melanin"][0].get<double>() >= 0.0 &&
                             a["melanin"][1].get<double>() >= 0.0
                         ? ""
                         : "needs [eumelanin, pheomelanin], both >= 0";
          }}},
        {"lights",
         {{}, [](const json& a) { return whole(a["lights"], 1, 128) ? "" : "needs a number of lights 1 .. 128"; }}},
        {"env",
         {{},
          [](const json& a) {
              return a["env"].is_string() && !a["env"].get<std::string>().empty() ? "" : "needs a map file";
          }}},
        {"env_rotation",
         {{},
          [](const json& a) {
              return is_number(a["env_rotation"]) && std::abs(a["env_rotation"].get<double>()) <= 360.0
                         ? ""
                         : "needs degrees within -360 .. 360";
          }}},
        {"hair",
         {{},
          [](const json& a) {
              return a["hair"].is_string() && !a["hair"].get<std::string>().empty()
                         ? ""
                         : "needs \"procedural:STYLE\" or a hair file";
          }}},
        {"paint",
         {{"radius", "sigma_a_scale", "beta_R_scale", "strength", "falloff", "erase", "mask"},
          [](const json& a) {
              const json& p = a["paint"];
              if (!p.is_array() || p.empty()) return "needs a list of [x, y] window pixels";
              for (const json& point : p)
                  if (!numbers(point, 2)) return "needs a list of [x, y] window pixels";
              if (a.contains("radius") && !(is_number(a["radius"]) && a["radius"].get<double>() > 0.0))
                  return "\"radius\" must be > 0 pixels";
              if (a.contains("sigma_a_scale") && !numbers(a["sigma_a_scale"], 3))
                  return "\"sigma_a_scale\" must be [r, g, b]";
              if (a.contains("beta_R_scale") && !is_number(a["beta_R_scale"]))
                  return "\"beta_R_scale\" must be a number";
              if (a.contains("strength") && !is_number(a["strength"])) return "\"strength\" must be a number";
              if (a.contains("falloff") && !is_number(a["falloff"])) return "\"falloff\" must be a number";
              if (a.contains("erase") && !a["erase"].is_boolean()) return "\"erase\" must be true or false";
              if (a.contains("mask") && !numbers(a["mask"], 2))
                  return "\"mask\" must be [from, to] root (0) to tip (1)";
              if (!a.contains("sigma_a_scale") && !a.contains("beta_R_scale") && a.value("erase", false) != true)
                  return "needs \"sigma_a_scale\" or \"beta_R_scale\" (what it paints), or \"erase\": true";
              return "";
          }}},
        {"undo",
         {{},
          [](const json& a) {
              return a["undo"] == true || whole(a["undo"], 1, 1000) ? "" : "needs a number of steps (or true)";
          }}},
        {"redo",
         {{},
          [](const json& a) {
              return a["redo"] == true || whole(a["redo"], 1, 1000) ? "" : "needs a number of steps (or true)";
          }}},
        {"save_preset",
         {{}, [](const json& a) { return has_extension(a["save_preset"], {".json"}) ? "" : "needs a .json file"; }}},
        {"load_preset", {{}, [](const json& a) { return a["load_preset"].is_string() ? "" : "needs a file"; }}},
        {"screenshot",
         {{"size"},
          [](const json& a) {
              if (!has_extension(a["screenshot"], {".png", ".exr"})) return std::string("needs a .png or .exr file");
              if (a.contains("size") &&
                  !(a["size"].is_array() && a["size"].size() == 2 && whole(a["size"][0]) && whole(a["size"][1]) &&
                    within_render_range(a["size"][0], "width") && within_render_range(a["size"][1], "height")))
                  return "\"size\" must be [width, height], " + render_range("width").text("");
              return std::string();
          }}},
        {"window_screenshot",
         {{},
          [](const json& a) {
              return has_extension(a["window_screenshot"], {".png", ".exr"}) ? "" : "needs a .png or .exr file";
          }}},
        {"budget",
         {{},
          [](const json& a) {
              return a["budget"].is_number() && a["budget"].get<double>() >= 0.0 && a["budget"].get<double>() <= 1.0
                         ? ""
                         : "needs a relative L1 in [0, 1] (0.05 = 5%)";
          }}},
        {"wait", {{}, [](const json& a) { return whole(a["wait"], 0, 100000) ? "" : "needs a number of frames"; }}},
        {"wait_ms", {{}, [](const json& a) { return whole(a["wait_ms"], 0, 3600000) ? "" : "needs milliseconds"; }}},
        {"panel", {{}, [](const json& a) { return a["panel"].is_boolean() ? "" : "needs true or false"; }}},
        {"resize",
         {{},
          [](const json& a) {
              const json& v = a["resize"];
              return v.is_array() && v.size() == 2 && whole(v[0], 64, 8192) && whole(v[1], 48, 8192)
                         ? ""
                         : "needs [width, height], 64x48 .. 8192x8192";
          }}},
        {"paint_mode", {{}, [](const json& a) { return a["paint_mode"].is_boolean() ? "" : "needs true or false"; }}},
        {"viewport_scale",
         {{},
          [](const json& a) {
              return is_number(a["viewport_scale"]) && a["viewport_scale"].get<double>() >= 0.05 &&
                             a["viewport_scale"].get<double>() <= 1.0
                         ? ""
                         : "needs 0.05 .. 1";
          }}},
        {"report", {{}, [](const json& a) { return a["report"].is_string() ? "" : "needs a label"; }}},
        {"refinement",
         {{},
          [](const json& a) {
              const json& v = a["refinement"];
              if (v == "auto") return std::string();
              if (!v.is_object())
                  return std::string("needs \"auto\" or {\"items_per_step\", \"bands\", \"steps_per_frame\"}");
              for (const auto& item : v.items()) {
                  const std::string& k = item.key();
                  if (k != "items_per_step" && k != "bands" && k != "steps_per_frame")
                      return "unknown option '" + k + "' (known: items_per_step, bands, steps_per_frame)";
              }
              if (v.contains("items_per_step") && !whole(v["items_per_step"], 0, 1 << 20))
                  return std::string("\"items_per_step\" must be 0 (the loop budget's) .. 1048576");
              if (v.contains("bands") && !whole(v["bands"], 1, 16384))
                  return std::string("\"bands\" must be 1 .. 16384");
              if (v.contains("steps_per_frame") && !whole(v["steps_per_frame"], 0, 100000))
                  return std::string("\"steps_per_frame\" must be 0 (by the time budget) .. 100000");
              return std::string();
          }}},
    };
    return r;
}

std::string known_actions() {
    std::string s;
    for (const auto& [name, rule] : rules()) s += (s.empty() ? "" : ", ") + name;
    return s;
}

} // namespace

std::string ScriptAction::describe() const { return "action " + std::to_string(number) + " (" + name + ")"; }

std::string Script::resolve(const std::string& relative) const {
    if (relative.empty() || relative[0] == '/') return relative;
    return (std::filesystem::path(dir) / relative).lexically_normal().string();
}

Script load_script(const std::string& path) {
    json j = read_json_file(path, "script");
    if (!j.is_array()) throw InputError("script " + path + " must be a JSON list of actions");
    Script s;
    s.path = path;
    std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
    s.dir = parent.string();
    for (size_t i = 0; i < j.size(); ++i) {
        const json& a = j[i];
        std::string where = "script " + path + ", action " + std::to_string(i + 1);
        if (!a.is_object()) throw InputError(where + ": an action is an object such as {\"set\": \"eta=1.6\"}");
        std::string name;
        for (const auto& item : a.items())
            if (rules().count(item.key())) {
                if (!name.empty())
                    throw InputError(where + ": two actions (" + name + ", " + item.key() + ") in one object");
                name = item.key();
            }
        if (name.empty()) throw InputError(where + ": no known action (known: " + known_actions() + ")");
        const ActionRule& rule = rules().at(name);
        for (const auto& item : a.items())
            if (item.key() != name && !rule.options.count(item.key()))
                throw InputError(where + " (" + name + "): unknown option '" + item.key() + "'");
        std::string problem = rule.check(a);
        if (!problem.empty()) throw InputError(where + " (" + name + "): " + problem);
        s.actions.push_back({i + 1, name, a});
    }
    return s;
}

} // namespace hairshade
