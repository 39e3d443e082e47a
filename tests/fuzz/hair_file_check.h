// Shared by the .hair and .data fuzz targets: read the input as a hair file of that extension and check
// what read_hair_file promises of the strands it returns.
#pragma once
#include <cmath>

#include "fuzz_util.h"
#include "hair/hair_file.h"

namespace hairshade::fuzz {

inline void read_and_check_hair_file(const uint8_t* data, size_t size, const char* extension, const char* target) {
    const std::string path = input_as_file(data, size, extension);
    expect_input_error_only(target, [&] {
        std::vector<std::string> warnings;
        HairFileOptions options;
        options.warnings = &warnings;
        StrandSet s = read_hair_file(path, options);
        require(s.strand_count() > 0, target, "a hair file read has strands");
        for (float r : s.radius) require(std::isfinite(r) && r > 0.0f, target, "radii finite and > 0");
        for (const glm::vec3& p : s.points)
            require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), target, "points finite");
    });
}

} // namespace hairshade::fuzz
