// The paint brush: what it writes into the strands' per-point modifiers (sigma_a scale, beta_R scale), where along them, and where a stroke dabs.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "hair/strands.h"
#include "render/picked_sample.h"

namespace hairshade {

struct Brush {
    float radius_px = 16.0f;                    // window pixels
    glm::vec3 sigma_a_scale{0.25f, 0.3f, 0.4f}; // multiplies sigma_a (darker above 1; the default lightens and warms)
    float beta_R_scale = 1.0f;                  // multiplies beta_R (a wider highlight above 1)
    bool paint_colour = true;                   // write the sigma_a scale
    bool paint_highlight = true;                // write the beta_R scale
    float strength = 1.0f;                      // 0 .. 1: how far a dab moves a point toward the brush's values
    float falloff = 0.5f;                       // 0 .. 1: the outer fraction of the radius over which a dab fades
    bool erase = false;                         // move toward unpainted (every scale 1) instead
    float mask_from = 0.0f, mask_to = 1.0f;     // paint only points this far root (0) to tip (1)
};

// The scales a brush may write (the beta_R scale keeps the highlight a Gaussian of sensible width).
inline constexpr float kMinSigmaScale = 0.01f, kMaxSigmaScale = 100.0f;
inline constexpr float kMinBetaScale = 0.1f, kMaxBetaScale = 10.0f;

// Checks the brush's values (radius in (0, 1000], scales within the limits above, strength and falloff in
// 0 .. 1, 0 <= mask_from < mask_to <= 1); throws InputError.
void validate_brush(const Brush& b);

// A dab's weight at distance `x` radii from its centre: 1 inside 1 - falloff, then a smoothstep to 0 at 1.
float brush_falloff(float x, float falloff);

// One dab on the paint layer (one scale vector a point of `hair`, 1 unpainted): every point next to a picked
// sample (the two ends of the sample's segment: fully from the half of the segment next to it, fading to 0 at
// the far end) is moved toward the
// brush's values (or 1, erasing) in log space by strength x falloff(sample distance / radius), points outside
// the root-to-tip mask not at all. Samples of strands past the hair's are ignored. Returns how many points changed.
size_t apply_dab(std::vector<glm::vec4>& paint, const StrandSet& hair, const std::vector<PickedSample>& samples,
                 float radius_px, const Brush& brush);

// The dab centres along a stroke from `from` to `to`: spaced at most half a radius apart, `to` last
// and `from` not included (it was dabbed by the previous segment).
std::vector<glm::vec2> stroke_dabs(glm::vec2 from, glm::vec2 to, float radius);

} // namespace hairshade
