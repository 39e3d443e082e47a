// Root-to-tip gradients, layer products, the modifiers along a segment and the paint file format.
#include "hair/point_modifiers.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "glsl_mirror.h"
#include "input_error.h"
#include "io/atomic_file.h"

namespace hairshade {

namespace {

constexpr char kPaintMagic[8] = {'H', 'S', 'P', 'A', 'I', 'N', 'T', '1'};

void put_u32(std::string& out, uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(char((v >> (8 * k)) & 0xFFu));
}
void put_f32(std::string& out, float f) {
    uint32_t v;
    std::memcpy(&v, &f, 4);
    put_u32(out, v);
}
uint32_t get_u32(const std::string& in, size_t at) {
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= uint32_t(uint8_t(in[at + k])) << (8 * k);
    return v;
}
float get_f32(const std::string& in, size_t at) {
    uint32_t v = get_u32(in, at);
    float f;
    std::memcpy(&f, &v, 4);
    return f;
}

} // namespace

void check_gradient(const StrandGradient& g) {
    if (!(g.melanin >= 0.05f && g.melanin <= 20.0f)) throw InputError("hair.gradient.melanin must be in [0.05, 20]");
    if (!(g.beta_R >= 0.1f && g.beta_R <= 10.0f)) throw InputError("hair.gradient.beta_R must be in [0.1, 10]");
    if (!(g.start >= 0.0f && g.start <= 0.95f)) throw InputError("hair.gradient.start must be in [0, 0.95]");
}

float root_to_tip(const StrandSet& hair, size_t strand, uint32_t point) {
    uint32_t first = hair.strand_start[strand], last = hair.strand_start[strand + 1] - 1;
    return last > first ? float(point - first) / float(last - first) : 0.0f;
}

std::vector<glm::vec4> gradient_modifiers(const StrandSet& hair, const StrandGradient& g) {
    check_gradient(g);
    if (g.identity()) return {};
    std::vector<glm::vec4> out(hair.points.size(), glm::vec4(1.0f));
    for (size_t s = 0; s < hair.strand_count(); ++s)
        for (uint32_t i = hair.strand_start[s]; i < hair.strand_start[s + 1]; ++i) {
            float u = root_to_tip(hair, s, i);
            float f = u <= g.start ? 0.0f : (u - g.start) / (1.0f - g.start); // 0 at start .. 1 at the tip
            float m = std::pow(g.melanin, f), b = std::pow(g.beta_R, f);
            out[i] = glm::vec4(m, m, m, b);
        }
    return out;
}

std::vector<glm::vec4> combine_point_modifiers(const std::vector<glm::vec4>& a, const std::vector<glm::vec4>& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    if (a.size() != b.size()) throw InputError("point modifier layers of different point counts");
    std::vector<glm::vec4> out(a.size());
    for (size_t i = 0; i < a.size(); ++i) out[i] = a[i] * b[i];
    return out;
}

glm::vec4 modifiers_along(const StrandSet& hair, size_t strand, uint32_t first, float t) {
    glm::vec4 m = hair.modifiers[strand];
    if (hair.point_modifiers.empty()) return m;
    uint32_t next = first + 1 < hair.strand_start[strand + 1] ? first + 1 : first;
    return sl::hs_modifiers_along(m, hair.point_modifiers[first], hair.point_modifiers[next], t);
}

std::string paint_file_bytes(const std::vector<glm::vec4>& paint, size_t strands) {
    std::string out(kPaintMagic, kPaintMagic + 8);
    put_u32(out, uint32_t(paint.size()));
    put_u32(out, uint32_t(strands));
    uint32_t painted = 0;
    for (const glm::vec4& m : paint) painted += m != glm::vec4(1.0f);
    put_u32(out, painted);
    for (size_t i = 0; i < paint.size(); ++i) {
        if (paint[i] == glm::vec4(1.0f)) continue;
        put_u32(out, uint32_t(i));
        for (int c = 0; c < 4; ++c) put_f32(out, paint[i][c]);
    }
    return out;
}

void save_paint_file(const std::string& path, const std::vector<glm::vec4>& paint, size_t strands) {
    write_file_atomically(path, paint_file_bytes(paint, strands), "paint file");
}

std::vector<glm::vec4> load_paint_file(const std::string& path, const StrandSet& hair) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot open paint file " + path);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < 20 || std::memcmp(bytes.data(), kPaintMagic, 8) != 0)
        throw InputError("paint file " + path + " is not a hairshade paint file (HSPAINT1)");
    uint32_t points = get_u32(bytes, 8), strands = get_u32(bytes, 12), painted = get_u32(bytes, 16);
    if (points != hair.points.size() || strands != hair.strand_count())
        throw InputError("paint file " + path + " was painted on a hair of " + std::to_string(strands) +
                         " strands and " + std::to_string(points) + " points; this hair has " +
                         std::to_string(hair.strand_count()) + " and " + std::to_string(hair.points.size()));
    if (bytes.size() != 20 + size_t(painted) * 20)
        throw InputError("paint file " + path + " is truncated or has trailing bytes");
    if (painted == 0) return {};
    std::vector<glm::vec4> out(points, glm::vec4(1.0f));
    for (uint32_t k = 0; k < painted; ++k) {
        size_t at = 20 + size_t(k) * 20;
        uint32_t i = get_u32(bytes, at);
        if (i >= points) throw InputError("paint file " + path + ": point " + std::to_string(i) + " past the hair's");
        glm::vec4 m(get_f32(bytes, at + 4), get_f32(bytes, at + 8), get_f32(bytes, at + 12), get_f32(bytes, at + 16));
        for (int c = 0; c < 4; ++c)
            if (!(std::isfinite(m[c]) && m[c] > 0.0f))
                throw InputError("paint file " + path + ": point " + std::to_string(i) +
                                 " has a scale that is not positive");
        out[i] = m;
    }
    return out;
}

} // namespace hairshade
