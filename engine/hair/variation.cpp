// Per-strand seeded factors on sigma_a and beta_R in the strands' modifiers.
#include "hair/variation.h"

#include "input_error.h"

namespace hairshade {

namespace {

// splitmix64 of (seed, strand, which): uniform in [0, 1).
float uniform(uint32_t seed, uint64_t strand, uint64_t which) {
    uint64_t z = (uint64_t(seed) << 32) ^ (strand * 0xD1B54A32D192ED03ull) ^ (which << 60);
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return float(z >> 40) / float(1u << 24);
}

} // namespace

void check_variation(const StrandVariation& v) {
    if (!(v.melanin >= 0.0f && v.melanin <= 0.9f)) throw InputError("hair.variation.melanin must be in [0, 0.9]");
    if (!(v.beta_R >= 0.0f && v.beta_R <= 0.9f)) throw InputError("hair.variation.beta_R must be in [0, 0.9]");
}

void apply_variation(StrandSet& hair, const StrandVariation& v) {
    check_variation(v);
    if (v.melanin == 0.0f && v.beta_R == 0.0f) return;
    for (size_t k = 0; k < hair.modifiers.size(); ++k) {
        float melanin = 1.0f + v.melanin * (2.0f * uniform(v.seed, k, 0) - 1.0f);
        float beta_R = 1.0f + v.beta_R * (2.0f * uniform(v.seed, k, 1) - 1.0f);
        hair.modifiers[k] *= glm::vec4(melanin, melanin, melanin, beta_R);
    }
}

} // namespace hairshade
