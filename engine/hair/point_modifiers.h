// Per-point modifiers (StrandSet::point_modifiers): root-to-tip gradients, combining layers, the value along a segment, paint files.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "hair/strands.h"

namespace hairshade {

// hair.gradient.*: sigma_a (the melanin: sigma_a is linear in the concentrations) and beta_R scaled from 1 at
// `start` (a fraction of the strand's points, root 0 .. tip 1) to the given factor at the tip, geometric in
// between (so that 0.5 at the tip is 0.71 half way); 1 before `start`.
struct StrandGradient {
    float melanin = 1.0f; // the tip's sigma_a factor, 0.05 .. 20
    float beta_R = 1.0f;  // the tip's beta_R factor, 0.1 .. 10
    float start = 0.0f;   // 0 .. 0.95
    bool identity() const { return melanin == 1.0f && beta_R == 1.0f; }
};

// InputError "hair.gradient.<key> must be ..." for a value out of range.
void check_gradient(const StrandGradient& g);

// A strand point's position root (0) to tip (1): its index within the strand over the strand's last index.
float root_to_tip(const StrandSet& hair, size_t strand, uint32_t point);

// The gradient's per-point modifiers for `hair` (empty for the identity gradient).
std::vector<glm::vec4> gradient_modifiers(const StrandSet& hair, const StrandGradient& g);

// The product of two per-point layers, either of which may be empty (all 1): empty when both are.
std::vector<glm::vec4> combine_point_modifiers(const std::vector<glm::vec4>& a, const std::vector<glm::vec4>& b);

// The modifiers a shade sees at fraction `t` (0 .. 1) of the segment from point `first` to `first + 1`:
// the strand's times the points' interpolated as a + (b - a) t (exactly 1 between unpainted points), as
// glsl/hair_radiance.glsl's hs_fiber_at has them.
glm::vec4 modifiers_along(const StrandSet& hair, size_t strand, uint32_t first, float t);

// A paint file (hair.paint, the editor's presets): the painted points of a hair, "HSPAINT1", the hair's point
// and strand counts (uint32), the number of painted points, then each as its index (uint32) and its four
// scales (float32), little-endian. Points not listed are unpainted (1).
std::string paint_file_bytes(const std::vector<glm::vec4>& paint, size_t strands);
// Writes it atomically (io/atomic_file.h).
void save_paint_file(const std::string& path, const std::vector<glm::vec4>& paint, size_t strands);
// Reads one for `hair`: one scale vector a point (empty when the file paints nothing); InputError when the
// file cannot be read, is not a paint file, or was painted on a hair of other point or strand counts.
std::vector<glm::vec4> load_paint_file(const std::string& path, const StrandSet& hair);

} // namespace hairshade
