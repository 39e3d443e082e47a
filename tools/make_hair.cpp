// Writes hair files from the procedural styles (deterministic): data/hair/curly.hair by default, test files by options.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include <glm/vec3.hpp>

#include "hair/hair_file.h"
#include "hair/procedural.h"

namespace {

void usage() {
    std::fprintf(stderr,
                 "usage: hairshade_make_hair [OUT.hair] [--style S] [--strands N] [--segments N] [--seed N]\n"
                 "                           [--radius R] [--z-up] [--scale F] [--offset X,Y,Z]\n"
                 "with no options: data/hair/curly.hair (1,000 curly strands of 32 segments, seed 7, radius 0.02).\n"
                 "--z-up turns the y-up style to z-up ((x, y, z) -> (x, -z, y)); --scale multiplies points and\n"
                 "radii; --offset is added last (the file's own units).\n");
}

} // namespace

int main(int argc, char** argv) {
    using namespace hairshade;
    std::string out = std::string(HAIRSHADE_DATA_DIR) + "/hair/curly.hair";
    ProceduralHair spec;
    spec.style = "curly";
    spec.strands = 1000;
    spec.segments = 32; // 8 a turn
    spec.curl_turns = 4.0f;
    spec.curl_radius = 0.6f;
    spec.radius = 0.02f; // the bundled scene's fibre radius
    spec.seed = 7;
    bool z_up = false;
    float scale = 1.0f;
    glm::vec3 offset(0.0f);
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        bool has_value = i + 1 < argc;
        if (a == "--z-up") {
            z_up = true;
        } else if (a == "--style" && has_value) {
            spec.style = argv[++i];
        } else if (a == "--strands" && has_value) {
            spec.strands = std::atoi(argv[++i]);
        } else if (a == "--segments" && has_value) {
            spec.segments = std::atoi(argv[++i]);
        } else if (a == "--seed" && has_value) {
            spec.seed = uint32_t(std::atoi(argv[++i]));
        } else if (a == "--radius" && has_value) {
            spec.radius = std::strtof(argv[++i], nullptr);
        } else if (a == "--scale" && has_value) {
            scale = std::strtof(argv[++i], nullptr);
        } else if (a == "--offset" && has_value) {
            if (std::sscanf(argv[++i], "%f,%f,%f", &offset.x, &offset.y, &offset.z) != 3) {
                usage();
                return 2;
            }
        } else if (!a.empty() && a[0] != '-') {
            out = a;
        } else {
            usage();
            return 2;
        }
    }
    try {
        StrandSet hair = generate_hair(spec);
        for (glm::vec3& p : hair.points) {
            if (z_up) p = glm::vec3(p.x, -p.z, p.y);
            p = scale * p + offset;
        }
        for (float& r : hair.radius) r *= scale;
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
