// A set of hair strands as polylines: points, strand offsets, per-point radius (optional transparency, colour), tangents.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace hairshade {

struct StrandSet {
    std::vector<glm::vec3> points;
    std::vector<uint32_t> strand_start; // strand s owns points [strand_start[s], strand_start[s + 1]); size strands + 1
    std::vector<float> radius;          // per point, world units
    std::vector<glm::vec3> major_axis;  // per strand: the cross-section's major axis (phi = 0)
    std::vector<glm::vec4> modifiers;   // per strand: sigma_a scale (rgb), beta_R scale (1 = the scene's)
    // Optional, per point (empty: every scale 1): sigma_a scale (rgb) and beta_R scale times the strand's,
    // interpolated linearly along each segment (root-to-tip gradients, painting: hair/point_modifiers.h).
    std::vector<glm::vec4> point_modifiers;
    // Optional, per point, as a hair file gives them (empty when the source has none): transparency
    // (0 opaque .. 1 clear) and colour (linear RGB 0 .. 1).
    std::vector<float> transparency;
    std::vector<glm::vec3> color;

    size_t strand_count() const { return strand_start.empty() ? 0 : strand_start.size() - 1; }
    size_t segment_count() const { return points.size() - strand_count(); }
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return 0.5f * (min + max); }
    float radius() const; // half the diagonal
};

Bounds bounds_of(const StrandSet& s);

// Unit tangents root -> tip: central differences inside a strand, one-sided at its ends. Where the
// difference is zero (repeated points, a strand folding back on itself) a point takes the nearest
// defined tangent of its strand, the next one first; a strand whose points all coincide gets +x.
std::vector<glm::vec3> strand_tangents(const StrandSet& s);

// What append_strands gives the points of a set that lacks an optional array the other set has.
inline constexpr float kDefaultTransparency = 0.0f;     // opaque
inline const glm::vec3 kDefaultColor{1.0f, 1.0f, 1.0f}; // white

// Checks the structure (offsets, sizes, at least two points a strand, finite values; transparency,
// colour and point modifiers, when present, one a point and finite) and fills missing per-strand arrays with defaults;
// throws InputError naming the first problem.
void finalize_strands(StrandSet& s, const char* what);

// Appends `other` to `into` (for layering copies of a hair). When only one of them has transparency
// or colour, the other's points get kDefaultTransparency / kDefaultColor, so the arrays stay one a point.
void append_strands(StrandSet& into, const StrandSet& other);

} // namespace hairshade
