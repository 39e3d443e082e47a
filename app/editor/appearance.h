// What the editor's undo covers: the scattering parameters, the lobe switches and gains, the exposure and the painted per-strand modifiers.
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

    // The gains the renderer gets: a lobe that is off has gain 0.
    glm::vec3 effective_lobe_gains() const;
};

// Equal parameters, lobes and exposure, and the same modifier array (by identity: a stroke makes a new one).
bool operator==(const Appearance& a, const Appearance& b);
inline bool operator!=(const Appearance& a, const Appearance& b) { return !(a == b); }

// Unpainted modifiers for `strands` strands (every scale 1).
std::shared_ptr<const std::vector<glm::vec4>> unpainted_modifiers(size_t strands);

} // namespace hairshade
