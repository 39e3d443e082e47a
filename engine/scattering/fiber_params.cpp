// Parameter table, validation and setting by name for FiberParams (DESIGN §3).
#include "scattering/fiber_params.h"

#include <cmath>
#include <sstream>

#include "input_error.h"

namespace hairshade {

const std::vector<ParamSpec>& param_specs() {
    static const std::vector<ParamSpec> specs = {
        {"eta", "", 1.2, 2.0, 1.5, 1.6, "index of refraction", &FiberParams::eta},
        {"alpha_R_deg", "deg", -20.0, 20.0, -10.0, -5.0, "R highlight shift (negative: toward the root)",
         &FiberParams::alpha_R_deg},
        {"beta_R_deg", "deg", 1.0, 20.0, 5.0, 10.0, "R highlight width (standard deviation)", &FiberParams::beta_R_deg},
        {"sigma_a", "1/radius", 0.0, 50.0, 0.0, 20.0, "absorption per unit fibre radius, RGB", nullptr},
        {"eccentricity", "", 0.85, 1.15, 0.85, 1.0, "cross-section axis ratio a (TRT only)",
         &FiberParams::eccentricity},
        {"w_c_deg", "deg", 2.0, 45.0, 10.0, 25.0, "caustic (glint) width", &FiberParams::w_c_deg},
        {"delta_eta", "", 0.05, 1.0, 0.2, 0.4, "caustic fade range in eta'", &FiberParams::delta_eta},
        {"k_G", "", 0.0, 10.0, 0.5, 5.0, "glint intensity", &FiberParams::k_G},
        {"delta_h_M", "", 0.0, 1.0, 0.5, 0.5, "largest caustic width in h", &FiberParams::delta_h_M},
    };
    return specs;
}

const ParamSpec* find_param(const std::string& name) {
    for (const ParamSpec& s : param_specs())
        if (name == s.name) return &s;
    return nullptr;
}

namespace {

void check_value(const ParamSpec& s, double v, const char* suffix) {
    if (std::isfinite(v) && v >= s.min && v <= s.max) return;
    std::ostringstream msg;
    msg << "parameter '" << s.name << suffix << "' = " << v << " is outside its valid range [" << s.min << ", " << s.max
        << "]" << (*s.unit ? " " : "") << s.unit;
    throw InputError(msg.str());
}

const char* channel_suffix(int c) {
    static const char* suffixes[] = {"[0] (red)", "[1] (green)", "[2] (blue)"};
    return suffixes[c];
}

} // namespace

std::string unknown_param_message(const std::string& name) {
    std::string known;
    for (const ParamSpec& k : param_specs()) known += std::string(known.empty() ? "" : ", ") + k.name;
    return "unknown parameter '" + name + "' (known: " + known + ")";
}

void validate(const FiberParams& p) {
    for (const ParamSpec& s : param_specs()) {
        if (s.field)
            check_value(s, p.*s.field, "");
        else
            for (int c = 0; c < 3; ++c) check_value(s, p.sigma_a[c], channel_suffix(c));
    }
}

void set_param(FiberParams& p, const std::string& name, const std::vector<double>& values) {
    const ParamSpec* s = find_param(name);
    if (!s) throw InputError(unknown_param_message(name));
    if (s->field) {
        if (values.size() != 1) throw InputError("parameter '" + name + "' takes one number");
        check_value(*s, values[0], "");
        p.*s->field = values[0];
        return;
    }
    if (values.size() == 1) {
        check_value(*s, values[0], "");
        p.sigma_a = {values[0], values[0], values[0]};
        return;
    }
    if (values.size() != 3) throw InputError("parameter 'sigma_a' takes one number or three (r, g, b)");
    for (int c = 0; c < 3; ++c) check_value(*s, values[c], channel_suffix(c));
    p.sigma_a = {values[0], values[1], values[2]};
}

bool same_params(const FiberParams& a, const FiberParams& b) {
    return a.eta == b.eta && a.alpha_R_deg == b.alpha_R_deg && a.beta_R_deg == b.beta_R_deg && a.sigma_a == b.sigma_a &&
           a.eccentricity == b.eccentricity && a.w_c_deg == b.w_c_deg && a.delta_eta == b.delta_eta && a.k_G == b.k_G &&
           a.delta_h_M == b.delta_h_M;
}

} // namespace hairshade
