// The path tracer's random numbers: PCG32 streams seeded from (pixel, seed), so a pixel's samples depend
// on nothing else (not the thread that renders it, nor the order of the pixels).
#pragma once
#include <cstdint>

namespace hairshade {

// SplitMix64's finaliser: a well-mixed 64-bit hash of a 64-bit key.
inline uint64_t mix64(uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

// O'Neill's PCG32 (XSH RR): 64-bit state, odd increment, 32-bit outputs.
class Rng {
public:
    Rng(uint64_t seed, uint64_t stream) : inc_((stream << 1u) | 1u) {
        next_u32();
        state_ += seed;
        next_u32();
    }
    // The stream of pixel `pixel` of a render with seed `seed`.
    static Rng for_pixel(uint64_t pixel, uint64_t seed) { return Rng(mix64(seed ^ mix64(pixel)), mix64(pixel + 1)); }

    uint32_t next_u32() {
        uint64_t old = state_;
        state_ = old * 6364136223846793005ull + inc_;
        uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
        uint32_t rot = uint32_t(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }
    // Uniform in [0, 1): 24 random bits, so never 1 in float.
    float uniform() { return float(next_u32() >> 8) * (1.0f / 16777216.0f); }

private:
    uint64_t state_ = 0;
    uint64_t inc_;
};

} // namespace hairshade
