// Simple seeded procedural hair until the hairstyle work of the hair issue: a flat sheet and a head of hair.
#pragma once
#include <cstdint>
#include <string>

#include "hair/strands.h"

namespace hairshade {

struct ProceduralHair {
    std::string style = "head"; // "head" (strands over a scalp) or "sheet" (parallel strands in a plane)
    int strands = 2000;
    int segments = 27;          // per strand
    float radius = 0.006f;      // fibre radius, world units (a head is about 20 units across)
    uint32_t seed = 1;
    int layers = 1;             // sheet: copies stacked behind the first, 0.5 units apart
    float wave = 0.0f;          // head: amplitude of a sideways wave, world units
};

// Deterministic for a given spec. Throws InputError for an unknown style or counts out of range.
StrandSet generate_hair(const ProceduralHair& spec);

} // namespace hairshade
