// The JSON value checks of settings_from_json.
#include "scene/settings_json.h"

#include <cmath>

#include "input_error.h"

namespace hairshade::settings_json_detail {

double number_of(const nlohmann::json& v, const std::string& where, bool whole) {
    if (!v.is_number()) throw InputError(where + " must be a number (got " + v.dump() + ")");
    double d = v.get<double>();
    if (!std::isfinite(d)) throw InputError(where + " is not finite");
    if (whole && d != std::floor(d)) throw InputError(where + " must be a whole number (got " + v.dump() + ")");
    return d;
}

bool boolean_of(const nlohmann::json& v, const std::string& where) {
    if (!v.is_boolean()) throw InputError(where + " must be true or false (got " + v.dump() + ")");
    return v.get<bool>();
}

std::string string_of(const nlohmann::json& v, const std::string& where) {
    if (!v.is_string()) throw InputError(where + " must be a string (got " + v.dump() + ")");
    return v.get<std::string>();
}

glm::vec3 vec3_of(const nlohmann::json& v, const std::string& where) {
    if (!v.is_array() || v.size() != 3) throw InputError(where + " must be [x, y, z] (got " + v.dump() + ")");
    glm::vec3 out;
    for (int c = 0; c < 3; ++c) {
        if (!v[c].is_number() || !std::isfinite(v[c].get<double>()))
            throw InputError(where + " must be three finite numbers (got " + v.dump() + ")");
        out[c] = v[c].get<float>();
    }
    return out;
}

} // namespace hairshade::settings_json_detail
