// Child strands from guides: a disc of root offsets carried along each guide in a transported frame, jittered, clumped, cut.
#include "hair/children.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "input_error.h"

namespace hairshade {

namespace {

constexpr float kTwoPi = 6.2831853f;
constexpr int kMaxChildren = 256;

// splitmix64: a child's uniform numbers from (seed, guide, child, which), independent of any order.
float uniform(uint32_t seed, uint64_t guide, uint64_t child, uint64_t which) {
    uint64_t z = (uint64_t(seed) << 32) ^ (guide * 0x9E3779B97F4A7C15ull) ^ (child << 8) ^ which;
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return float(z >> 40) / float(1u << 24); // [0, 1)
}

// A unit vector normal to `t`.
glm::vec3 normal_to(const glm::vec3& t) {
    glm::vec3 helper = std::abs(t.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    return glm::normalize(glm::cross(t, helper));
}

// The guide's frame (n, b) at each of its points, n carried along the tangents by projection.
void transported_frame(const std::vector<glm::vec3>& tangents, uint32_t begin, uint32_t end, std::vector<glm::vec3>& n,
                       std::vector<glm::vec3>& b) {
    n.resize(end - begin);
    b.resize(end - begin);
    for (uint32_t i = begin; i < end; ++i) {
        const glm::vec3& t = tangents[i];
        glm::vec3 carried = i == begin ? normal_to(t) : n[i - begin - 1] - glm::dot(n[i - begin - 1], t) * t;
        float len = glm::length(carried);
        n[i - begin] = len > 1e-6f ? carried / len : normal_to(t);
        b[i - begin] = glm::cross(t, n[i - begin]);
    }
}

template <class T>
T lerp(const T& a, const T& b, float f) {
    return a + f * (b - a);
}

} // namespace

void check_children(const ChildStrands& c) {
    if (c.count < 0 || c.count > kMaxChildren)
        throw InputError("hair.children.count must be 0 .. " + std::to_string(kMaxChildren) + " children a guide");
    if (!(std::isfinite(c.radius) && c.radius > 0.0f && c.radius <= 100.0f))
        throw InputError("hair.children.radius must be in (0, 100] world units");
    if (!(std::isfinite(c.jitter) && c.jitter >= 0.0f && c.jitter <= 100.0f))
        throw InputError("hair.children.jitter must be in [0, 100] world units");
    if (!(c.clump >= 0.0f && c.clump <= 1.0f)) throw InputError("hair.children.clump must be in [0, 1]");
    if (!(c.length_variation >= 0.0f && c.length_variation <= 0.9f))
        throw InputError("hair.children.length_variation must be in [0, 0.9]");
}

StrandSet with_children(const StrandSet& guides, const ChildStrands& c) {
    check_children(c);
    if (c.count == 0) return guides;
    const size_t strands = guides.strand_count();
    const size_t total = guides.points.size() * size_t(1 + c.count);
    if (total > size_t(UINT32_MAX))
        throw InputError("hair.children.count: " + std::to_string(total) + " points are too many");
    const bool has_transparency = !guides.transparency.empty(), has_color = !guides.color.empty();
    StrandSet out = guides;
    out.points.reserve(total);
    out.radius.reserve(total);
    out.strand_start.reserve(strands * size_t(1 + c.count) + 1);
    out.major_axis.reserve(strands * size_t(1 + c.count));
    out.modifiers.reserve(strands * size_t(1 + c.count));
    if (has_transparency) out.transparency.reserve(total);
    if (has_color) out.color.reserve(total);
    const std::vector<glm::vec3> tangents = strand_tangents(guides);
    std::vector<glm::vec3> fn, fb;
    for (size_t g = 0; g < strands; ++g) {
        const uint32_t begin = guides.strand_start[g], end = guides.strand_start[g + 1];
        const int n = int(end - begin);
        transported_frame(tangents, begin, end, fn, fb);
        for (int k = 0; k < c.count; ++k) {
            float r = c.radius * std::sqrt(uniform(c.seed, g, uint64_t(k), 0));
            float a = kTwoPi * uniform(c.seed, g, uint64_t(k), 1);
            float jr = c.jitter * std::sqrt(uniform(c.seed, g, uint64_t(k), 2));
            float ja = kTwoPi * uniform(c.seed, g, uint64_t(k), 3);
            float length = 1.0f - c.length_variation * uniform(c.seed, g, uint64_t(k), 4);
            glm::vec2 root(r * std::cos(a), r * std::sin(a)), drift(jr * std::cos(ja), jr * std::sin(ja));
            for (int p = 0; p < n; ++p) {
                float t = float(p) / float(n - 1);
                float x = t * length * float(n - 1);
                int i = std::min(int(x), n - 2);
                float f = x - float(i);
                glm::vec2 o = (root + t * drift) * (1.0f - c.clump * t);
                glm::vec3 nn = lerp(fn[size_t(i)], fn[size_t(i) + 1], f),
                          bb = lerp(fb[size_t(i)], fb[size_t(i) + 1], f);
                float ln = glm::length(nn), lb = glm::length(bb);
                if (ln > 1e-6f) nn /= ln;
                if (lb > 1e-6f) bb /= lb;
                const uint32_t at = begin + uint32_t(i);
                out.points.push_back(lerp(guides.points[at], guides.points[at + 1], f) + o.x * nn + o.y * bb);
                out.radius.push_back(lerp(guides.radius[at], guides.radius[at + 1], f));
                if (has_transparency)
                    out.transparency.push_back(lerp(guides.transparency[at], guides.transparency[at + 1], f));
                if (has_color) out.color.push_back(lerp(guides.color[at], guides.color[at + 1], f));
            }
            out.strand_start.push_back(uint32_t(out.points.size()));
            out.major_axis.push_back(guides.major_axis[g]);
            out.modifiers.push_back(guides.modifiers[g]);
        }
    }
    finalize_strands(out, "child strands");
    return out;
}

} // namespace hairshade
