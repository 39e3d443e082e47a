// Fuzz target: SRBF light lists (engine/srbf/srbf_lights.cpp's lights_from_json, as a lights file is read).
#include <cmath>

#include <glm/geometric.hpp>

#include "fuzz_util.h"
#include "scene/scene.h"
#include "srbf/srbf_lights.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace hairshade;
    const std::string path = fuzz::input_as_file(data, size, ".json");
    fuzz::expect_input_error_only("fuzz_lights", [&] {
        const std::vector<SrbfLight> lights = lights_from_json(read_json_file(path, "lights file"), path);
        for (const SrbfLight& l : lights) {
            fuzz::require(std::abs(glm::length(l.xi) - 1.0f) < 1e-4f, "fuzz_lights", "xi is a unit vector");
            fuzz::require(l.lambda > 0.0f && l.lambda <= 8.0f, "fuzz_lights", "lambda in (0, 8]");
            fuzz::require(std::isfinite(l.L.x) && std::isfinite(l.L.y) && std::isfinite(l.L.z) && l.L.x >= 0.0f &&
                              l.L.y >= 0.0f && l.L.z >= 0.0f,
                          "fuzz_lights", "L finite and >= 0");
        }
    });
    return 0;
}
