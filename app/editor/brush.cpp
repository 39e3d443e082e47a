// Brush validation, dabbing and the modifier update.
#include "brush.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "input_error.h"

namespace hairshade {

namespace {

void check_scale(float v, float lo, float hi, const char* what) {
    if (!(v >= lo && v <= hi))
        throw InputError(std::string("brush ") + what + " must be within " + std::to_string(lo) + " .. " +
                         std::to_string(hi) + " (got " + std::to_string(v) + ")");
}

} // namespace

void validate_brush(const Brush& b) {
    if (!(b.radius_px > 0.0f && b.radius_px <= 1000.0f))
        throw InputError("brush radius must be within (0, 1000] pixels");
    for (int c = 0; c < 3; ++c) check_scale(b.sigma_a_scale[c], kMinSigmaScale, kMaxSigmaScale, "sigma_a scale");
    check_scale(b.beta_R_scale, kMinBetaScale, kMaxBetaScale, "beta_R scale");
    if (!(b.strength >= 0.0f && b.strength <= 1.0f)) throw InputError("brush strength must be within 0 .. 1");
}

size_t apply_brush(std::vector<glm::vec4>& modifiers, const std::vector<uint32_t>& strands, const Brush& brush) {
    size_t changed = 0;
    for (uint32_t s : strands) {
        if (s >= modifiers.size()) continue;
        glm::vec4& m = modifiers[s];
        glm::vec4 before = m;
        // mixed in log space, so that a half-strength dab of 4x gives 2x
        auto toward = [&](float current, float target) {
            return std::exp(std::log(current) + brush.strength * (std::log(target) - std::log(current)));
        };
        if (brush.paint_colour)
            for (int c = 0; c < 3; ++c)
                m[c] = brush.strength >= 1.0f ? brush.sigma_a_scale[c] : toward(m[c], brush.sigma_a_scale[c]);
        if (brush.paint_highlight) m.w = brush.strength >= 1.0f ? brush.beta_R_scale : toward(m.w, brush.beta_R_scale);
        if (m != before) ++changed;
    }
    return changed;
}

std::vector<glm::vec2> stroke_dabs(glm::vec2 from, glm::vec2 to, float radius) {
    float length = glm::length(to - from);
    int steps = std::max(1, int(std::ceil(length / std::max(0.5f * radius, 0.5f))));
    std::vector<glm::vec2> dabs;
    for (int i = 1; i <= steps; ++i) dabs.push_back(from + (to - from) * (float(i) / float(steps)));
    return dabs;
}

} // namespace hairshade
