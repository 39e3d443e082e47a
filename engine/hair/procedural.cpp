// Seeded procedural strands: a sheet of parallel strands, and hair grown from a spherical scalp that falls.
#include "hair/procedural.h"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "input_error.h"

namespace hairshade {

namespace {

// A sheet in the plane z = -0.5 layer: strands along -y from y = 5 to -5, spread over x in [-5, 5].
StrandSet sheet(const ProceduralHair& h) {
    StrandSet s;
    s.strand_start.push_back(0);
    std::mt19937 rng(h.seed);
    std::uniform_real_distribution<float> jitter(-0.5f, 0.5f);
    int per_layer = h.strands;
    for (int layer = 0; layer < h.layers; ++layer) {
        for (int k = 0; k < per_layer; ++k) {
            float x = -5.0f + 10.0f * (float(k) + 0.5f + 0.3f * jitter(rng)) / float(per_layer);
            for (int i = 0; i <= h.segments; ++i) {
                float t = float(i) / float(h.segments);
                s.points.push_back(glm::vec3(x, 5.0f - 10.0f * t, -0.5f * float(layer)));
                s.radius.push_back(h.radius);
            }
            s.strand_start.push_back(uint32_t(s.points.size()));
            s.major_axis.push_back(glm::vec3(0.0f, 0.0f, 1.0f));
            s.modifiers.push_back(glm::vec4(1.0f));
        }
    }
    return s;
}

// Roots on the upper part of a sphere of radius 9 (y up, the face towards +z left bare); each strand
// leaves along the scalp normal and bends down as it grows, with an optional sideways wave.
StrandSet head(const ProceduralHair& h) {
    StrandSet s;
    s.strand_start.push_back(0);
    std::mt19937 rng(h.seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const float scalp = 9.0f;
    int made = 0;
    while (made < h.strands) {
        // uniform on the sphere, kept where the scalp is: above the ears, and not over the face
        float y = 2.0f * unit(rng) - 1.0f;
        float a = 6.2831853f * unit(rng);
        float r = std::sqrt(std::max(0.0f, 1.0f - y * y));
        glm::vec3 n(r * std::sin(a), y, r * std::cos(a));
        if (n.y < -0.05f || (n.z > 0.35f && n.y < 0.55f)) continue;
        float length = 14.0f + 6.0f * unit(rng);
        float phase = 6.2831853f * unit(rng);
        glm::vec3 side = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), n + glm::vec3(0.0f, 0.0f, 1e-3f)));
        glm::vec3 p = scalp * n, dir = n;
        float step = length / float(h.segments);
        for (int i = 0; i <= h.segments; ++i) {
            float t = float(i) / float(h.segments);
            glm::vec3 wave = side * (h.wave * std::sin(phase + 12.0f * t) * t);
            s.points.push_back(p + wave);
            s.radius.push_back(h.radius);
            // gravity turns the direction towards -y; the scalp pushes it outward near the root
            dir = glm::normalize(dir + glm::vec3(0.0f, -0.35f, 0.0f));
            glm::vec3 next = p + dir * step;
            float reach = glm::length(next);
            if (reach < scalp + 0.2f) next *= (scalp + 0.2f) / reach;
            p = next;
        }
        s.strand_start.push_back(uint32_t(s.points.size()));
        s.major_axis.push_back(side);
        s.modifiers.push_back(glm::vec4(1.0f));
        ++made;
    }
    return s;
}

} // namespace

StrandSet generate_hair(const ProceduralHair& spec) {
    if (spec.strands < 1 || spec.strands > 2000000)
        throw InputError("hair.strands must be 1 .. 2000000 (got " + std::to_string(spec.strands) + ")");
    if (spec.segments < 1 || spec.segments > 1000)
        throw InputError("hair.segments must be 1 .. 1000 (got " + std::to_string(spec.segments) + ")");
    if (!(spec.radius > 0.0f) || spec.radius > 1.0f) throw InputError("hair.radius must be in (0, 1] world units");
    if (spec.layers < 1 || spec.layers > 64) throw InputError("hair.layers must be 1 .. 64");
    StrandSet s;
    if (spec.style == "sheet")
        s = sheet(spec);
    else if (spec.style == "head")
        s = head(spec);
    else
        throw InputError("unknown procedural hair style '" + spec.style + "' (known: head, sheet)");
    finalize_strands(s, "procedural hair");
    return s;
}

} // namespace hairshade
