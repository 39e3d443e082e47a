// Settings sections of a scene (render, camera, shadows) to and from JSON by their key tables.
#pragma once
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/setting_spec.h"

namespace hairshade {

// The JSON keys of a table.
template <class S>
std::set<std::string> setting_keys(const std::vector<SettingSpec<S>>& specs) {
    std::set<std::string> keys;
    for (const SettingSpec<S>& s : specs) keys.insert(s.key);
    return keys;
}

namespace settings_json_detail {
// InputError "<where> must be a number" / "... a whole number" / "... is not finite"; the value otherwise.
double number_of(const nlohmann::json& v, const std::string& where, bool whole);
bool boolean_of(const nlohmann::json& v, const std::string& where);
std::string string_of(const nlohmann::json& v, const std::string& where);
glm::vec3 vec3_of(const nlohmann::json& v, const std::string& where);
} // namespace settings_json_detail

// Sets the members of `out` named by the keys of `obj` (a section; keys not in the table are the caller's to
// refuse), each of its table's type: InputError "<section>.<key> must be ..." for a value of another type or
// an unknown choice. Ranges are validate()'s (an int beyond an int's range is refused here).
template <class S>
void settings_from_json(const nlohmann::json& obj, const std::vector<SettingSpec<S>>& specs, const std::string& section,
                        S& out) {
    using namespace settings_json_detail;
    for (const SettingSpec<S>& s : specs) {
        if (!obj.contains(s.key)) continue;
        const nlohmann::json& v = obj[s.key];
        const std::string where = section + "." + s.key;
        if (auto m = std::get_if<int S::*>(&s.field)) {
            double d = number_of(v, where, true);
            if (!(d >= -2147483648.0 && d <= 2147483647.0))
                throw InputError(out_of_range_message(where, s.range, s.unit, number_text(d)));
            out.*(*m) = int(d);
        } else if (auto m = std::get_if<float S::*>(&s.field)) {
            out.*(*m) = float(number_of(v, where, false));
        } else if (auto m = std::get_if<bool S::*>(&s.field)) {
            out.*(*m) = boolean_of(v, where);
        } else if (auto m = std::get_if<glm::vec3 S::*>(&s.field)) {
            out.*(*m) = vec3_of(v, where);
        } else if (auto f = std::get_if<OptionalVec3Field<S>>(&s.field)) {
            f->set(out, vec3_of(v, where));
        } else if (auto c = std::get_if<ChoiceField<S>>(&s.field)) {
            std::string name = string_of(v, where);
            int i = 0;
            while (i < c->count && name != c->name(i)) ++i;
            if (i == c->count)
                throw InputError(where + " must be one of " + choice_names(*c) + " (got '" + name + "')");
            c->set(out, i);
        }
    }
}

// Writes every key of the table from `v` into `obj` (an unset optional vec3 removes its key).
template <class S>
void settings_to_json(const S& v, const std::vector<SettingSpec<S>>& specs, nlohmann::json& obj) {
    if (!obj.is_object()) obj = nlohmann::json::object();
    for (const SettingSpec<S>& s : specs) {
        if (auto m = std::get_if<int S::*>(&s.field)) {
            obj[s.key] = v.*(*m);
        } else if (auto m = std::get_if<float S::*>(&s.field)) {
            obj[s.key] = v.*(*m);
        } else if (auto m = std::get_if<bool S::*>(&s.field)) {
            obj[s.key] = v.*(*m);
        } else if (auto m = std::get_if<glm::vec3 S::*>(&s.field)) {
            const glm::vec3& x = v.*(*m);
            obj[s.key] = {x.x, x.y, x.z};
        } else if (auto f = std::get_if<OptionalVec3Field<S>>(&s.field)) {
            if (const std::optional<glm::vec3>& x = f->get(v))
                obj[s.key] = {x->x, x->y, x->z};
            else
                obj.erase(s.key);
        } else if (auto c = std::get_if<ChoiceField<S>>(&s.field)) {
            obj[s.key] = c->name(c->get(v));
        }
    }
}

} // namespace hairshade
