// Strand set helpers: bounds, polyline tangents, validation, concatenation.
#include "hair/strands.h"

#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "input_error.h"

namespace hairshade {

float Bounds::radius() const { return 0.5f * glm::length(max - min); }

Bounds bounds_of(const StrandSet& s) {
    Bounds b;
    if (s.points.empty()) return b;
    b.min = b.max = s.points[0];
    for (size_t i = 0; i < s.points.size(); ++i) {
        float r = s.radius.empty() ? 0.0f : s.radius[i];
        b.min = glm::min(b.min, s.points[i] - glm::vec3(r));
        b.max = glm::max(b.max, s.points[i] + glm::vec3(r));
    }
    return b;
}

std::vector<glm::vec3> strand_tangents(const StrandSet& s) {
    std::vector<glm::vec3> t(s.points.size(), glm::vec3(1.0f, 0.0f, 0.0f));
    for (size_t k = 0; k < s.strand_count(); ++k) {
        uint32_t a = s.strand_start[k], b = s.strand_start[k + 1];
        for (uint32_t i = a; i < b; ++i) {
            glm::vec3 d = s.points[std::min(i + 1, b - 1)] - s.points[i > a ? i - 1 : a];
            float len = glm::length(d);
            t[i] = len > 0.0f ? d / len : (i > a ? t[i - 1] : glm::vec3(1.0f, 0.0f, 0.0f));
        }
    }
    return t;
}

void finalize_strands(StrandSet& s, const char* what) {
    auto fail = [&](const std::string& why) { throw InputError(std::string(what) + ": " + why); };
    if (s.strand_start.size() < 2) fail("no strands");
    if (s.strand_start.front() != 0 || s.strand_start.back() != s.points.size())
        fail("strand offsets do not cover the " + std::to_string(s.points.size()) + " points");
    for (size_t k = 0; k + 1 < s.strand_start.size(); ++k)
        if (s.strand_start[k + 1] < s.strand_start[k] + 2)
            fail("strand " + std::to_string(k) + " has fewer than two points");
    for (size_t i = 0; i < s.points.size(); ++i)
        if (!std::isfinite(s.points[i].x) || !std::isfinite(s.points[i].y) || !std::isfinite(s.points[i].z))
            fail("point " + std::to_string(i) + " is not finite");
    if (s.radius.empty()) s.radius.assign(s.points.size(), 0.004f);
    if (s.radius.size() != s.points.size()) fail("radius count differs from the point count");
    for (size_t i = 0; i < s.radius.size(); ++i)
        if (!(s.radius[i] > 0.0f) || !std::isfinite(s.radius[i])) fail("radius of point " + std::to_string(i) + " is not positive");
    size_t n = s.strand_count();
    if (s.major_axis.empty()) s.major_axis.assign(n, glm::vec3(0.0f, 0.0f, 1.0f));
    if (s.modifiers.empty()) s.modifiers.assign(n, glm::vec4(1.0f));
    if (s.major_axis.size() != n || s.modifiers.size() != n) fail("per-strand arrays differ from the strand count");
}

void append_strands(StrandSet& into, const StrandSet& other) {
    uint32_t base = uint32_t(into.points.size());
    if (into.strand_start.empty()) into.strand_start.push_back(0);
    into.points.insert(into.points.end(), other.points.begin(), other.points.end());
    into.radius.insert(into.radius.end(), other.radius.begin(), other.radius.end());
    for (size_t k = 1; k < other.strand_start.size(); ++k) into.strand_start.push_back(base + other.strand_start[k]);
    into.major_axis.insert(into.major_axis.end(), other.major_axis.begin(), other.major_axis.end());
    into.modifiers.insert(into.modifiers.end(), other.modifiers.begin(), other.modifiers.end());
}

} // namespace hairshade
