// Fuzz target: the checks of a decoded environment map (engine/image/env_map.cpp's check_environment_map,
// downsample and lookup) fed texel arrays of any size and value; OpenImageIO's decoders are not ours.
// Input: width, height (one byte each, 0 .. 255), channels (1 .. 4), the policy, then float texels
// (little-endian; the rest of the map, if the input is short, is 0).
#include <cmath>
#include <cstring>

#include "fuzz_util.h"
#include "image/env_map.h"

namespace {

bool finite_non_negative(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && v.x >= 0.0f && v.y >= 0.0f && v.z >= 0.0f;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace hairshade;
    if (size < 4) return 0;
    const int width = data[0], height = data[1], channels = 1 + data[2] % 4;
    const RepairPolicy policy = data[3] % 2 ? RepairPolicy::Repair : RepairPolicy::Reject;
    EnvironmentMap map;
    map.radiance = Image(width, height, channels);
    map.source = "fuzzed map";
    const size_t floats = std::min(map.radiance.pixels.size(), (size - 4) / sizeof(float));
    if (floats > 0) std::memcpy(map.radiance.pixels.data(), data + 4, floats * sizeof(float));
    fuzz::expect_input_error_only("fuzz_env_map", [&] {
        check_environment_map(map, policy);
        fuzz::require(map.radiance.channels == 3, "fuzz_env_map", "a checked map is RGB");
        for (float v : map.radiance.pixels)
            fuzz::require(std::isfinite(v) && v >= 0.0f, "fuzz_env_map", "a checked map's texels are finite, >= 0");
        for (int y = 0; y < map.radiance.height; ++y)
            fuzz::require(map.texel_solid_angle(y) >= 0.0, "fuzz_env_map", "solid angles >= 0");
        for (const glm::vec3& d :
             {glm::vec3(0, 1, 0), glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::vec3(0.3f, -0.2f, -1)})
            fuzz::require(finite_non_negative(map.lookup(d)), "fuzz_env_map", "lookups finite and >= 0");
        const int w = std::max(2, (map.radiance.width / 2) & ~1);
        const EnvironmentMap small = downsample(map, w);
        for (float v : small.radiance.pixels)
            fuzz::require(std::isfinite(v) && v >= 0.0f, "fuzz_env_map", "a downsampled map's texels are finite, >= 0");
    });
    return 0;
}
