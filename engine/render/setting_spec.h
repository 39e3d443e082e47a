// One key of a settings section (render.*, camera.*, shadows.*): its type, range, unit, meaning and member.
#pragma once
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "input_error.h"

namespace hairshade {

// A choice among an enum's values 0 .. count - 1, each named by `name` ("xu", "reference").
template <class S>
struct ChoiceField {
    int (*get)(const S&);
    void (*set)(S&, int);
    const char* (*name)(int);
    int count;
};

// A vec3 that may be absent (camera.eye).
template <class S>
struct OptionalVec3Field {
    const std::optional<glm::vec3>& (*get)(const S&);
    void (*set)(S&, const std::optional<glm::vec3>&);
};

// Where a setting lives in its struct S; the alternative is its type (int, float, bool, vec3, an optional
// vec3, a choice).
template <class S>
using SettingField =
    std::variant<int S::*, float S::*, bool S::*, glm::vec3 S::*, OptionalVec3Field<S>, ChoiceField<S>>;

// The valid values of a number (of each component of a vec3); an unbounded side is infinite. NaN and
// infinities are never valid.
struct SettingRange {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool min_open = false, max_open = false;
    const char* zero_means = nullptr; // 0 is valid too and means this ("auto"; "off" where 0 is the minimum)

    bool contains(double v) const;
    std::string text(const char* unit) const;        // "1 .. 32", "(0, 100]", "0 (auto) or 8 .. 512", ">= 0", "any"
    std::string requirement(const char* unit) const; // after "must": "be 1 .. 32", "not be negative", "be positive"
};

// Ranges: closed(1, 32) is 1 .. 32, at_least(1) >= 1, above(0) > 0, open_closed(0, 1) (0, 1], open(1, 170)
// (1, 170), any_value() any finite number.
constexpr SettingRange closed(double min, double max) { return {min, max, false, false, nullptr}; }
constexpr SettingRange at_least(double min) {
    return {min, std::numeric_limits<double>::infinity(), false, false, nullptr};
}
constexpr SettingRange above(double min) {
    return {min, std::numeric_limits<double>::infinity(), true, false, nullptr};
}
constexpr SettingRange open_closed(double min, double max) { return {min, max, true, false, nullptr}; }
constexpr SettingRange open(double min, double max) { return {min, max, true, true, nullptr}; }
constexpr SettingRange any_value() { return {}; }

template <class S>
struct SettingSpec {
    const char* key; // the JSON key in its section
    SettingField<S> field;
    SettingRange range; // numbers only
    const char* unit;   // "" when none
    const char* meaning;
    double slider_min = 0.0, slider_max = 0.0; // the editor's slider, a practical part of the range (0, 0: none)
};

// "int", "float", "bool", "vec3" (an optional vec3 too), "choice": by SettingField's alternatives, in order.
template <class S>
const char* setting_type_name(const SettingSpec<S>& s) {
    static const char* names[] = {"int", "float", "bool", "vec3", "vec3", "choice"};
    return names[s.field.index()];
}

// The choice's names, ", "-separated ("xu, reference").
template <class S>
std::string choice_names(const ChoiceField<S>& c) {
    std::string out;
    for (int i = 0; i < c.count; ++i) out += std::string(i ? ", " : "") + c.name(i);
    return out;
}

// The spec of `key` in `specs`, or null.
template <class S>
const SettingSpec<S>* find_setting(const std::vector<SettingSpec<S>>& specs, const std::string& key) {
    for (const SettingSpec<S>& s : specs)
        if (key == s.key) return &s;
    return nullptr;
}

// A ChoiceField for the enum member `Member` (of type E S::*) named by `Name` (const char* (*)(E)), with
// `Count` values 0 .. Count - 1.
template <class T>
struct MemberOf;
template <class S, class E>
struct MemberOf<E S::*> {
    using Struct = S;
    using Value = E;
};
template <auto Member, auto Name, int Count>
ChoiceField<typename MemberOf<decltype(Member)>::Struct> choice_field() {
    using S = typename MemberOf<decltype(Member)>::Struct;
    using E = typename MemberOf<decltype(Member)>::Value;
    return {[](const S& s) { return int(s.*Member); }, [](S& s, int v) { s.*Member = E(v); },
            [](int v) -> const char* { return Name(E(v)); }, Count};
}

// An OptionalVec3Field for the std::optional<glm::vec3> member `Member`.
template <auto Member>
OptionalVec3Field<typename MemberOf<decltype(Member)>::Struct> optional_vec3_field() {
    using S = typename MemberOf<decltype(Member)>::Struct;
    return {[](const S& s) -> const std::optional<glm::vec3>& { return s.*Member; },
            [](S& s, const std::optional<glm::vec3>& v) { s.*Member = v; }};
}

// A number as a message or table shows it: whole numbers in full ("1572864"), others by %g ("0.05").
std::string number_text(double v);

// "<where> must <requirement> (got <value>)".
std::string out_of_range_message(const std::string& where, const SettingRange& range, const char* unit,
                                 const std::string& got);

// The value of setting `s` in `v` as text: "256", "0.05", "true", "xu", "[1, 1, 1]", "none" (an unset optional).
template <class S>
std::string setting_value_text(const SettingSpec<S>& s, const S& v) {
    struct Text {
        const S& v;
        std::string operator()(int S::*m) const { return std::to_string(v.*m); }
        std::string operator()(float S::*m) const { return number_text(v.*m); }
        std::string operator()(bool S::*m) const { return v.*m ? "true" : "false"; }
        std::string operator()(glm::vec3 S::*m) const { return vec3_text(v.*m); }
        std::string operator()(const OptionalVec3Field<S>& f) const { return f.get(v) ? vec3_text(*f.get(v)) : "none"; }
        std::string operator()(const ChoiceField<S>& c) const { return c.name(c.get(v)); }
        static std::string vec3_text(const glm::vec3& x) {
            return "[" + number_text(x.x) + ", " + number_text(x.y) + ", " + number_text(x.z) + "]";
        }
    };
    return std::visit(Text{v}, s.field);
}

// Throws InputError "<section>.<key> must ... (got <value>)" when `value` is outside the range of `key`, a
// number setting of `specs` (for a value held outside the struct, e.g. the editor's live exposure).
template <class S>
void check_setting(const std::vector<SettingSpec<S>>& specs, const char* key, const std::string& section,
                   double value) {
    const SettingSpec<S>* s = find_setting(specs, key);
    if (!s) throw std::logic_error(std::string("no setting ") + section + "." + key);
    if (!s->range.contains(value))
        throw InputError(out_of_range_message(section + "." + key, s->range, s->unit, number_text(value)));
}

// Throws InputError "<section>.<key> must <requirement> (got <value>)" for the first setting of `v`
// outside its range (a vec3: any component; NaN and infinities never pass).
template <class S>
void check_ranges(const S& v, const std::vector<SettingSpec<S>>& specs, const std::string& section) {
    for (const SettingSpec<S>& s : specs) {
        auto fail = [&] {
            throw InputError(out_of_range_message(section + "." + s.key, s.range, s.unit, setting_value_text(s, v)));
        };
        if (auto m = std::get_if<int S::*>(&s.field)) {
            if (!s.range.contains(v.*(*m))) fail();
        } else if (auto m = std::get_if<float S::*>(&s.field)) {
            if (!s.range.contains(v.*(*m))) fail();
        } else if (auto m = std::get_if<glm::vec3 S::*>(&s.field)) {
            for (int c = 0; c < 3; ++c)
                if (!s.range.contains((v.*(*m))[c])) fail();
        } else if (auto f = std::get_if<OptionalVec3Field<S>>(&s.field)) {
            if (const std::optional<glm::vec3>& x = f->get(v))
                for (int c = 0; c < 3; ++c)
                    if (!s.range.contains((*x)[c])) fail();
        } else if (auto c = std::get_if<ChoiceField<S>>(&s.field)) {
            int i = c->get(v);
            if (i < 0 || i >= c->count)
                throw InputError(section + "." + s.key + " must be one of " + choice_names(*c) + " (got value " +
                                 std::to_string(i) + ")");
        }
    }
}

} // namespace hairshade
