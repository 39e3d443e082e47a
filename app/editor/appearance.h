// What the editor's undo covers: the scattering parameters, the lobe switches and gains, the exposure, the per-strand modifiers and the per-point paint.
#pragma once
#include <array>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scattering/fiber_params.h"

namespace hairshade {

struct Appearance {
    FiberParams params;
    glm::vec3 lobe_gains{1.0f}; // R, TT, TRT
    std::array<bool, 3> lobe_on{true, true, true};
    float exposure = 0.0f; // stops
    // One a strand (StrandSet::modifiers); shared between snapshots, copied when a stroke changes it.
    std::shared_ptr<const std::vector<glm::vec4>> modifiers;
    // The paint: one scale vector a point (1 unpainted), times the scene's hair.gradient on upload; shared the same way.
    std::shared_ptr<const std::vector<glm::vec4>> paint;

    // The gains the renderer gets: a lobe that is off has gain 0.
    glm::vec3 effective_lobe_gains() const;
};

// Equal parameters, lobes and exposure, and the same modifier and paint arrays (by identity: a stroke makes new ones).
bool operator==(const Appearance& a, const Appearance& b);
inline bool operator!=(const Appearance& a, const Appearance& b) { return !(a == b); }

// Unpainted modifiers for `strands` strands (every scale 1).
std::shared_ptr<const std::vector<glm::vec4>> unpainted_modifiers(size_t strands);

// The paint a scene's hair starts with: hair.paint's, or unpainted (every scale 1) for `points` points.
std::shared_ptr<const std::vector<glm::vec4>> initial_paint(const std::vector<glm::vec4>& scene_paint, size_t points);

} // namespace hairshade
