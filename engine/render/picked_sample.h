// One MSAA sample under the brush: its front strand, where along that strand, and its pixel's distance from the disc's centre.
#pragma once
#include <cstdint>

namespace hairshade {

struct PickedSample {
    uint32_t strand = 0;
    float point = 0.0f;       // the strand's point index (0 at the root), fractional along a segment
    float distance_px = 0.0f; // the pixel centre's distance from the disc's centre
};

} // namespace hairshade
