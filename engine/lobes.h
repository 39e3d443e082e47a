// Per-lobe RGB results (R, TT, TRT) shared by the exact model, Xu's approximation and the reference.
#pragma once
#include <glm/vec3.hpp>

namespace hairshade {

struct Lobes {
    glm::dvec3 R{0.0};
    glm::dvec3 TT{0.0};
    glm::dvec3 TRT{0.0};

    glm::dvec3 total() const { return R + TT + TRT; }
    const glm::dvec3& lobe(int p) const { return p == 0 ? R : (p == 1 ? TT : TRT); }
    glm::dvec3& lobe(int p) { return p == 0 ? R : (p == 1 ? TT : TRT); }
};

inline const char* lobe_name(int p) { return p == 0 ? "R" : (p == 1 ? "TT" : "TRT"); }

} // namespace hairshade
