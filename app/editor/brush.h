// The paint brush: what it writes into the strands' modifiers (sigma_a scale, beta_R scale) and where a stroke dabs.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace hairshade {

struct Brush {
    float radius_px = 12.0f;                   // window pixels
    glm::vec3 sigma_a_scale{2.0f, 2.0f, 2.0f}; // multiplies the scene's sigma_a (darker above 1)
    float beta_R_scale = 1.0f;                 // multiplies beta_R (a wider highlight above 1)
    bool paint_colour = true;                  // write the sigma_a scale
    bool paint_highlight = true;               // write the beta_R scale
    float strength = 1.0f;                     // 0 .. 1: how far a dab moves a strand toward the brush's values
};

// The scales a brush may write (the beta_R scale keeps the highlight a Gaussian of sensible width).
inline constexpr float kMinSigmaScale = 0.01f, kMaxSigmaScale = 100.0f;
inline constexpr float kMinBetaScale = 0.1f, kMaxBetaScale = 10.0f;

// Checks the brush's values (radius in (0, 1000], scales within the limits above, strength in 0 .. 1);
// throws InputError.
void validate_brush(const Brush& b);

// Moves the modifiers of `strands` toward the brush's values (sigma_a scale in rgb, beta_R scale in w) by its
// strength. Ids past the end are ignored. Returns how many strands changed.
size_t apply_brush(std::vector<glm::vec4>& modifiers, const std::vector<uint32_t>& strands, const Brush& brush);

// The dab centres along a stroke from `from` to `to`: spaced at most half a radius apart, `to` last
// and `from` not included (it was dabbed by the previous segment).
std::vector<glm::vec2> stroke_dabs(glm::vec2 from, glm::vec2 to, float radius);

} // namespace hairshade
