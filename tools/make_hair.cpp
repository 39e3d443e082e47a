// Writes data/hair/curly.hair: 1,000 procedural curly strands of 32 segments over the head's scalp (deterministic).
#include <cstdio>
#include <exception>
#include <string>

#include "hair/hair_file.h"
#include "hair/procedural.h"

int main(int argc, char** argv) {
    using namespace hairshade;
    const std::string out = argc > 1 ? argv[1] : std::string(HAIRSHADE_DATA_DIR) + "/hair/curly.hair";
    ProceduralHair spec;
    spec.style = "curly";
    spec.strands = 1000;
    spec.segments = 32; // 8 a turn
    spec.curl_turns = 4.0f;
    spec.curl_radius = 0.6f;
    spec.radius = 0.02f; // the bundled scene's fibre radius
    spec.seed = 7;
    try {
        StrandSet hair = generate_hair(spec);
        write_hair_file(out, hair);
        Bounds b = bounds_of(hair);
        std::printf("wrote %s: %zu strands, %zu points, bounds (%.2f %.2f %.2f) .. (%.2f %.2f %.2f)\n", out.c_str(),
                    hair.strand_count(), hair.points.size(), b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hairshade_make_hair: %s\n", e.what());
        return 1;
    }
    return 0;
}
