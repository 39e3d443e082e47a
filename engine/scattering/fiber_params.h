// Fibre scattering parameters: names, units, defaults and valid ranges of DESIGN §3, with validation.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace hairshade {

// Angles in degrees, as at every interface; the shader side converts to radians.
struct FiberParams {
    double eta = 1.55;
    double alpha_R_deg = -7.5;
    double beta_R_deg = 7.5;
    std::array<double, 3> sigma_a = {0.54, 0.91, 1.78}; // per unit fibre radius: brown hair
    double eccentricity = 1.0;
    double w_c_deg = 15.0;
    double delta_eta = 0.3;
    double k_G = 1.0;
    double delta_h_M = 0.5;
};

// One scalar parameter (sigma_a's channels share one spec): valid range and Marschner's Table 1 range.
struct ParamSpec {
    const char* name;
    const char* unit;
    double min;
    double max;
    double typical_min;
    double typical_max;
    const char* meaning;
    double FiberParams::*field; // null for sigma_a
};

// Every parameter, in the order of DESIGN §3.
const std::vector<ParamSpec>& param_specs();

// The spec of a JSON key, or null when there is no such parameter.
const ParamSpec* find_param(const std::string& name);

// "unknown parameter 'name' (known: ...)"
std::string unknown_param_message(const std::string& name);

// Throws InputError naming the first parameter that is NaN or out of its valid range.
void validate(const FiberParams& p);
// Every parameter equal (the renderer and the editor skip work for the same values again).
bool same_params(const FiberParams& a, const FiberParams& b);

// Sets one parameter by its DESIGN §3 name ("sigma_a" takes three values); throws InputError on an
// unknown name or an out-of-range value.
void set_param(FiberParams& p, const std::string& name, const std::vector<double>& values);

} // namespace hairshade
