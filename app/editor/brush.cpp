// Brush validation, the falloff, dabbing and the per-point paint update.
#include "brush.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "hair/point_modifiers.h"
#include "input_error.h"

namespace hairshade {

namespace {

void check_scale(float v, float lo, float hi, const char* what) {
    if (!(v >= lo && v <= hi))
        throw InputError(std::string("brush ") + what + " must be within " + std::to_string(lo) + " .. " +
                         std::to_string(hi) + " (got " + std::to_string(v) + ")");
}

// mixed in log space, so that a half-strength dab of 4x gives 2x; a full one gives the target exactly
float toward(float current, float target, float amount) {
    if (amount >= 1.0f) return target;
    return std::exp(std::log(current) + amount * (std::log(target) - std::log(current)));
}

} // namespace

void validate_brush(const Brush& b) {
    if (!(b.radius_px > 0.0f && b.radius_px <= 1000.0f))
        throw InputError("brush radius must be within (0, 1000] pixels");
    for (int c = 0; c < 3; ++c) check_scale(b.sigma_a_scale[c], kMinSigmaScale, kMaxSigmaScale, "sigma_a scale");
    check_scale(b.beta_R_scale, kMinBetaScale, kMaxBetaScale, "beta_R scale");
    if (!(b.strength >= 0.0f && b.strength <= 1.0f)) throw InputError("brush strength must be within 0 .. 1");
    if (!(b.falloff >= 0.0f && b.falloff <= 1.0f)) throw InputError("brush falloff must be within 0 .. 1");
    if (!(b.mask_from >= 0.0f && b.mask_from < b.mask_to && b.mask_to <= 1.0f))
        throw InputError("brush mask must be a root-to-tip range within 0 .. 1 (from below to)");
}

float brush_falloff(float x, float falloff) {
    if (x >= 1.0f) return 0.0f;
    if (x <= 1.0f - falloff) return 1.0f;
    float s = (1.0f - x) / falloff; // 0 at the rim .. 1 where the fade begins
    return s * s * (3.0f - 2.0f * s);
}

size_t apply_dab(std::vector<glm::vec4>& paint, const StrandSet& hair, const std::vector<PickedSample>& samples,
                 float radius_px, const Brush& brush) {
    // each point's weight: the largest of its samples' (across the brush) times nearness along the segment
    std::unordered_map<uint32_t, float> weight;
    for (const PickedSample& s : samples) {
        if (s.strand >= hair.strand_count()) continue;
        float w = brush_falloff(s.distance_px / radius_px, brush.falloff);
        if (w <= 0.0f) continue;
        uint32_t first = hair.strand_start[s.strand], count = hair.strand_start[s.strand + 1] - first;
        float c = std::clamp(s.point, 0.0f, float(count - 1));
        uint32_t i = std::min(uint32_t(c), count - 1);
        float t = c - float(i);
        auto add = [&](uint32_t local, float near) {
            float u = root_to_tip(hair, s.strand, first + local);
            if (u < brush.mask_from || u > brush.mask_to || near <= 0.0f) return;
            float& at = weight[first + local];
            at = std::max(at, w * near);
        };
        // a sample in the half of the segment next to a point gives it the whole weight (so that a full-
        // strength dab, or erase, sets every point it covers exactly), fading to 0 at the segment's far end
        add(i, std::min(1.0f, 2.0f * (1.0f - t)));
        if (i + 1 < count) add(i + 1, std::min(1.0f, 2.0f * t));
    }
    size_t changed = 0;
    for (const auto& [point, w] : weight) {
        if (point >= paint.size()) continue;
        glm::vec4& m = paint[point];
        const glm::vec4 before = m;
        const float amount = brush.strength * w;
        for (int c = 0; c < 3; ++c)
            if (brush.erase || brush.paint_colour)
                m[c] = toward(m[c], brush.erase ? 1.0f : brush.sigma_a_scale[c], amount);
        if (brush.erase || brush.paint_highlight) m.w = toward(m.w, brush.erase ? 1.0f : brush.beta_R_scale, amount);
        changed += m != before;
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
