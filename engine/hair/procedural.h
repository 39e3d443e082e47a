// Seeded procedural hair: a flat sheet, and hairstyles (head, straight, wavy, curly) grown from a head-sized scalp.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "hair/head.h"
#include "hair/strands.h"

namespace hairshade {

struct ProceduralHair {
    // "head" (falling strands over a scalp, with an optional sideways wave), "straight" (the same strands
    // without a wave), "wavy" (a sideways wave of constant amplitude), "curly" (helical curls around the
    // falling direction) or "sheet" (parallel strands in a plane)
    std::string style = "head";
    int strands = 2000;
    int segments = 27;     // per strand (curly wants about 8 a turn to look round)
    float radius = 0.006f; // fibre radius, world units (a head is about 20 units across)
    uint32_t seed = 1;
    int layers = 1; // sheet: copies stacked behind the first, 0.5 units apart
    // head and wavy: amplitude of the sideways wave, world units; unset: the style's default (head 0,
    // wavy kDefaultWavyAmplitude); straight and curly ignore it
    std::optional<float> wave;
    float wave_periods = 3.0f; // wavy: whole waves along a strand
    float curl_radius = 0.6f;  // curly: radius of the helix, world units
    float curl_turns = 5.0f;   // curly: turns of the helix along a strand
};

inline constexpr float kDefaultWavyAmplitude = 0.8f;

// Deterministic for a given spec; head, straight, wavy and curly with the same seed, strands and
// segments share their roots and falling paths. Throws InputError for an unknown style or a parameter
// out of range.
StrandSet generate_hair(const ProceduralHair& spec);

// The scalp the head, straight, wavy and curly styles grow their roots on (a sphere of radius 9 at the
// origin; every root lies on it); none for the sheet.
std::optional<Ellipsoid> procedural_scalp(const ProceduralHair& spec);

} // namespace hairshade
