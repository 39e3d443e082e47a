// Strand set helpers: bounds, polyline tangents, validation, concatenation.
#include "hair/strands.h"

#include <algorithm>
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
    std::vector<int64_t> next_defined; // per point of a strand: the first point at or after it with a tangent
    for (size_t k = 0; k < s.strand_count(); ++k) {
        const int64_t a = s.strand_start[k], b = s.strand_start[k + 1];
        next_defined.assign(size_t(b - a), -1);
        bool all_defined = true;
        for (int64_t i = b - 1; i >= a; --i) {
            glm::vec3 d = s.points[size_t(std::min(i + 1, b - 1))] - s.points[size_t(i > a ? i - 1 : a)];
            float len = glm::length(d);
            if (len > 0.0f && std::isfinite(len)) {
                t[size_t(i)] = d / len;
                next_defined[size_t(i - a)] = i;
            } else {
                all_defined = false;
                next_defined[size_t(i - a)] = i + 1 < b ? next_defined[size_t(i + 1 - a)] : -1;
            }
        }
        if (all_defined) continue;
        // zero differences: the nearest defined tangent, the next one on a tie; +x when there is none
        int64_t previous = -1;
        for (int64_t i = a; i < b; ++i) {
            int64_t next = next_defined[size_t(i - a)];
            if (next == i) {
                previous = i;
                continue;
            }
            int64_t from = next >= 0 && (previous < 0 || next - i <= i - previous) ? next : previous;
            if (from >= 0) t[size_t(i)] = t[size_t(from)];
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
        if (!(s.radius[i] > 0.0f) || !std::isfinite(s.radius[i]))
            fail("radius of point " + std::to_string(i) + " is not positive");
    if (!s.transparency.empty()) {
        if (s.transparency.size() != s.points.size()) fail("transparency count differs from the point count");
        for (size_t i = 0; i < s.transparency.size(); ++i)
            if (!std::isfinite(s.transparency[i]))
                fail("transparency of point " + std::to_string(i) + " is not finite");
    }
    if (!s.color.empty()) {
        if (s.color.size() != s.points.size()) fail("colour count differs from the point count");
        for (size_t i = 0; i < s.color.size(); ++i)
            if (!std::isfinite(s.color[i].x) || !std::isfinite(s.color[i].y) || !std::isfinite(s.color[i].z))
                fail("colour of point " + std::to_string(i) + " is not finite");
    }
    if (!s.point_modifiers.empty()) {
        if (s.point_modifiers.size() != s.points.size()) fail("point modifier count differs from the point count");
        for (size_t i = 0; i < s.point_modifiers.size(); ++i) {
            const glm::vec4& m = s.point_modifiers[i];
            if (!(std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.z) && std::isfinite(m.w) && m.x > 0.0f &&
                  m.y > 0.0f && m.z > 0.0f && m.w > 0.0f))
                fail("point modifier of point " + std::to_string(i) + " is not a positive finite scale");
        }
    }
    size_t n = s.strand_count();
    if (s.major_axis.empty()) s.major_axis.assign(n, glm::vec3(0.0f, 0.0f, 1.0f));
    if (s.modifiers.empty()) s.modifiers.assign(n, glm::vec4(1.0f));
    if (s.major_axis.size() != n || s.modifiers.size() != n) fail("per-strand arrays differ from the strand count");
}

namespace {

// One optional per-point array of a concatenation: absent when both parts lack it, else one a point,
// `fill` standing in for the part that lacks it.
template <class T>
void append_optional(std::vector<T>& into, size_t into_points, const std::vector<T>& other, size_t other_points,
                     const T& fill) {
    if (into.empty() && other.empty()) return;
    into.resize(into_points, fill);
    if (other.empty())
        into.insert(into.end(), other_points, fill);
    else
        into.insert(into.end(), other.begin(), other.end());
}

} // namespace

void append_strands(StrandSet& into, const StrandSet& other) {
    uint32_t base = uint32_t(into.points.size());
    if (into.strand_start.empty()) into.strand_start.push_back(0);
    into.points.insert(into.points.end(), other.points.begin(), other.points.end());
    into.radius.insert(into.radius.end(), other.radius.begin(), other.radius.end());
    for (size_t k = 1; k < other.strand_start.size(); ++k) into.strand_start.push_back(base + other.strand_start[k]);
    into.major_axis.insert(into.major_axis.end(), other.major_axis.begin(), other.major_axis.end());
    into.modifiers.insert(into.modifiers.end(), other.modifiers.begin(), other.modifiers.end());
    append_optional(into.transparency, base, other.transparency, other.points.size(), kDefaultTransparency);
    append_optional(into.color, base, other.color, other.points.size(), kDefaultColor);
    append_optional(into.point_modifiers, base, other.point_modifiers, other.points.size(), glm::vec4(1.0f));
}

} // namespace hairshade
