// FiberParams to and from JSON objects with the key names of DESIGN §3.
#pragma once
#include <nlohmann/json.hpp>

#include "scattering/fiber_params.h"

namespace hairshade {

// Starts from the defaults and applies every key of obj; throws InputError naming an unknown key,
// a value of the wrong type, or a value out of range. `where` prefixes messages ("params").
FiberParams params_from_json(const nlohmann::json& obj, const std::string& where = "params");

nlohmann::json params_to_json(const FiberParams& p);

} // namespace hairshade
