// Per-strand random variation of melanin and the highlight width (hair.variation.*), through the strands' modifiers.
#pragma once
#include <cstdint>

#include "hair/strands.h"

namespace hairshade {

// hair.variation.*: each strand's sigma_a (its melanin: sigma_a is linear in the concentrations, so scaling
// it scales both) and beta_R are multiplied by seeded factors uniform in [1 - amount, 1 + amount], one pair
// a strand, through StrandSet::modifiers (what painting scales too; the shaders, the CPU shading and the path
// tracer all read them). Deterministic for a seed: a strand's factors depend only on the seed and its index.
struct StrandVariation {
    float melanin = 0.0f; // 0 .. 0.9
    float beta_R = 0.0f;  // 0 .. 0.9
    uint32_t seed = 1;
};

// InputError "hair.variation.<key> must be ..." for an amount out of range.
void check_variation(const StrandVariation& v);

// Multiplies each strand's modifiers by its factors (nothing for amounts of 0).
void apply_variation(StrandSet& hair, const StrandVariation& v);

} // namespace hairshade
