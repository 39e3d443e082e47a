// Fuzz target: Cem Yuksel .hair files (engine/hair/hair_file.cpp's read_hair_file).
#include <cmath>

#include "fuzz_util.h"
#include "hair/hair_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace hairshade;
    const std::string path = fuzz::input_as_file(data, size, ".hair");
    fuzz::expect_input_error_only("fuzz_hair_file", [&] {
        std::vector<std::string> warnings;
        HairFileOptions options;
        options.warnings = &warnings;
        StrandSet s = read_hair_file(path, options);
        fuzz::require(s.strand_count() > 0, "fuzz_hair_file", "a hair file read has strands");
        for (float r : s.radius) fuzz::require(std::isfinite(r) && r > 0.0f, "fuzz_hair_file", "radii finite and > 0");
        for (const glm::vec3& p : s.points)
            fuzz::require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "fuzz_hair_file",
                          "points finite");
    });
    return 0;
}
