// JSON reading and writing of FiberParams.
#include "scene/params_json.h"

#include "input_error.h"

namespace hairshade {

FiberParams params_from_json(const nlohmann::json& obj, const std::string& where) {
    if (!obj.is_object()) throw InputError(where + ": expected an object of parameters");
    FiberParams p;
    for (const auto& [key, value] : obj.items()) {
        const ParamSpec* spec = find_param(key);
        if (!spec) throw InputError(where + ": " + unknown_param_message(key));
        std::vector<double> values;
        if (value.is_number()) {
            values.push_back(value.get<double>());
        } else if (value.is_array() && !spec->field) {
            for (const auto& v : value) {
                if (!v.is_number())
                    throw InputError(where + "." + key + ": expected numbers (got " + value.dump() + ")");
                values.push_back(v.get<double>());
            }
        } else {
            throw InputError(where + "." + key + ": expected " + (spec->field ? "a number" : "a number or [r, g, b]") +
                             " (got " + value.dump() + ")");
        }
        try {
            set_param(p, key, values);
        } catch (const InputError& e) {
            throw InputError(where + ": " + e.what());
        }
    }
    return p;
}

nlohmann::json params_to_json(const FiberParams& p) {
    nlohmann::json j;
    for (const ParamSpec& s : param_specs()) {
        if (s.field)
            j[s.name] = p.*s.field;
        else
            j[s.name] = {p.sigma_a[0], p.sigma_a[1], p.sigma_a[2]};
    }
    return j;
}

} // namespace hairshade
