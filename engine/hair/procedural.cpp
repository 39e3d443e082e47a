// Seeded procedural strands: a sheet of parallel strands, and hairstyles grown from a spherical scalp that fall.
#include "hair/procedural.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <glm/geometric.hpp>

#include "input_error.h"

namespace hairshade {

namespace {

constexpr float kTwoPi = 6.2831853f;
constexpr float kScalpRadius = 9.0f;
constexpr float kScalpClearance = 0.2f; // strands stay this far above the scalp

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

// Where a strand grows from and how it differs from its neighbours.
struct ScalpRoot {
    glm::vec3 normal; // unit: the root is at kScalpRadius * normal
    float length;     // world units
    float phase;      // radians, for waves and curls
    glm::vec3 side;   // unit, horizontal, normal to the plane the falling strand stays in
};

// A root uniform on the sphere, kept where the scalp is: above the ears, and not over the face (+z).
ScalpRoot draw_root(std::mt19937& rng, std::uniform_real_distribution<float>& unit) {
    for (;;) {
        float y = 2.0f * unit(rng) - 1.0f;
        float a = kTwoPi * unit(rng);
        float r = std::sqrt(std::max(0.0f, 1.0f - y * y));
        glm::vec3 n(r * std::sin(a), y, r * std::cos(a));
        if (n.y < -0.05f || (n.z > 0.35f && n.y < 0.55f)) continue;
        ScalpRoot root;
        root.normal = n;
        root.length = 14.0f + 6.0f * unit(rng);
        root.phase = kTwoPi * unit(rng);
        root.side = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), n + glm::vec3(0.0f, 0.0f, 1e-3f)));
        return root;
    }
}

// The falling path: it leaves along the scalp normal and gravity bends it down, above the scalp. Calls
// at(t, p, dir) for the points t = i / segments, p on the path, dir the direction it arrived in.
template <class AtPoint>
void grow_path(const ScalpRoot& root, int segments, AtPoint at) {
    glm::vec3 p = kScalpRadius * root.normal, dir = root.normal;
    float step = root.length / float(segments);
    for (int i = 0; i <= segments; ++i) {
        float t = float(i) / float(segments);
        at(t, p, dir);
        dir = glm::normalize(dir + glm::vec3(0.0f, -0.35f, 0.0f));
        glm::vec3 next = p + dir * step;
        float reach = glm::length(next);
        if (reach < kScalpRadius + kScalpClearance) next *= (kScalpRadius + kScalpClearance) / reach;
        p = next;
    }
}

// 0 at the root, rising smoothly to 1 at t = ramp_end: waves and curls start at the scalp.
float from_root(float t, float ramp_end) {
    float x = std::min(1.0f, t / ramp_end);
    return x * x * (3.0f - 2.0f * x);
}

// The offset of a point from its falling path, per style.
glm::vec3 style_offset(const ProceduralHair& h, float amplitude, const ScalpRoot& root, float t, const glm::vec3& dir) {
    if (h.style == "head") return root.side * (amplitude * std::sin(root.phase + 12.0f * t) * t);
    if (h.style == "wavy")
        return root.side * (amplitude * std::sin(root.phase + kTwoPi * h.wave_periods * t) * from_root(t, 0.15f));
    if (h.style == "curly") {
        // a helix around the path, in the frame (side, the path's normal in its plane)
        glm::vec3 in_plane = glm::normalize(glm::cross(dir, root.side));
        float angle = root.phase + kTwoPi * h.curl_turns * t;
        return (h.curl_radius * from_root(t, 0.08f)) * (std::cos(angle) * root.side + std::sin(angle) * in_plane);
    }
    return glm::vec3(0.0f); // straight
}

// Strands over a sphere of radius 9 (y up, the face towards +z left bare), shaped by the style.
StrandSet scalp_hair(const ProceduralHair& h, float amplitude) {
    StrandSet s;
    s.strand_start.push_back(0);
    std::mt19937 rng(h.seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const bool curly = h.style == "curly";
    for (int made = 0; made < h.strands; ++made) {
        ScalpRoot root = draw_root(rng, unit);
        grow_path(root, h.segments, [&](float t, const glm::vec3& p, const glm::vec3& dir) {
            glm::vec3 offset = style_offset(h, amplitude, root, t, dir);
            glm::vec3 q = p + offset;
            if (curly && offset != glm::vec3(0.0f)) { // a curl turning towards the head lies on the scalp
                float reach = glm::length(q);
                if (reach < kScalpRadius + kScalpClearance) q *= (kScalpRadius + kScalpClearance) / reach;
            }
            s.points.push_back(q);
            s.radius.push_back(h.radius);
        });
        s.strand_start.push_back(uint32_t(s.points.size()));
        s.major_axis.push_back(root.side);
        s.modifiers.push_back(glm::vec4(1.0f));
    }
    return s;
}

std::string number_text(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", double(v));
    return text;
}

void check_range(float v, float lo, float hi, const char* key, const char* unit) {
    if (!(v >= lo && v <= hi))
        throw InputError(std::string("hair.procedural.") + key + " must be " + number_text(lo) + " .. " +
                         number_text(hi) + unit + " (got " + number_text(v) + ")");
}

} // namespace

StrandSet generate_hair(const ProceduralHair& spec) {
    if (spec.strands < 1 || spec.strands > 2000000)
        throw InputError("hair.procedural.strands must be 1 .. 2000000 (got " + std::to_string(spec.strands) + ")");
    if (spec.segments < 1 || spec.segments > 1000)
        throw InputError("hair.procedural.segments must be 1 .. 1000 (got " + std::to_string(spec.segments) + ")");
    if (!(spec.radius > 0.0f) || spec.radius > 1.0f)
        throw InputError("hair.procedural.radius must be in (0, 1] world units");
    if (spec.layers < 1 || spec.layers > 64) throw InputError("hair.procedural.layers must be 1 .. 64");
    check_range(spec.wave.value_or(0.0f), -10.0f, 10.0f, "wave", " world units");
    check_range(spec.wave_periods, 0.0f, 100.0f, "wave_periods", "");
    check_range(spec.curl_radius, 0.0f, 5.0f, "curl_radius", " world units");
    check_range(spec.curl_turns, 0.0f, 100.0f, "curl_turns", "");
    StrandSet s;
    if (spec.style == "sheet")
        s = sheet(spec);
    else if (spec.style == "head" || spec.style == "straight" || spec.style == "wavy" || spec.style == "curly")
        s = scalp_hair(spec, spec.wave.value_or(spec.style == "wavy" ? kDefaultWavyAmplitude : 0.0f));
    else
        throw InputError("unknown procedural hair style '" + spec.style +
                         "' (known: head, straight, wavy, curly, sheet)");
    finalize_strands(s, "procedural hair");
    return s;
}

std::optional<Ellipsoid> procedural_scalp(const ProceduralHair& spec) {
    if (spec.style == "sheet") return std::nullopt;
    return Ellipsoid{glm::vec3(0.0f), glm::vec3(kScalpRadius)};
}

} // namespace hairshade
