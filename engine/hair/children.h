// Child strands interpolated from guide curves, as groom tools make them: spread at the root, jitter, clumping, length variation.
#pragma once
#include <cstdint>

#include "hair/strands.h"

namespace hairshade {

// hair.children.*. Each guide keeps its place and gets `count` children. A child starts at the guide's root
// moved by a seeded offset uniform over the disc of `radius` (world units) normal to the guide's root tangent,
// and follows the guide point by point with that offset carried along the guide in a frame transported along
// its tangents (so children follow curls and waves). Along the child (t = 0 at the root .. 1 at the tip) the
// offset drifts linearly by a seeded vector of length up to `jitter` (world units, reached at the tip) and is
// then scaled by 1 - clump * t (clump 1: every child meets its guide at the tip). With length_variation v a
// child's length is the guide's times a seeded factor uniform in [1 - v, 1]; it has the guide's number of
// points, evenly spread in the guide's point parameter. Children copy the guide's radius, transparency and
// colour (interpolated), major axis and modifiers. Deterministic for a seed: a child's numbers depend only on
// the seed, its guide's index and its own.
struct ChildStrands {
    int count = 0;                 // children a guide, 0 .. 256 (0: none)
    float radius = 0.5f;           // world units, > 0 when count > 0
    float jitter = 0.0f;           // world units, >= 0
    float clump = 0.0f;            // 0 .. 1
    float length_variation = 0.0f; // 0 .. 0.9
    uint32_t seed = 1;
};

// InputError "hair.children.<key> must be ..." for a value out of range (checked with count 0 too).
void check_children(const ChildStrands& c);

// The guides followed by their children: guide g's children are strands guides + g * count .. + count - 1.
StrandSet with_children(const StrandSet& guides, const ChildStrands& c);

} // namespace hairshade
