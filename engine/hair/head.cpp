// Heads: the ellipsoid mesh, the ellipsoid fitted to a hair file's roots, the structural checks and bounds.
#include "hair/head.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include <glm/geometric.hpp>

#include "input_error.h"

namespace hairshade {

HeadMesh ellipsoid_mesh(const Ellipsoid& e, int slices, int stacks) {
    if (slices < 3 || stacks < 2) throw InputError("head: an ellipsoid mesh needs at least 3 slices and 2 stacks");
    if (!(e.radii.x > 0.0f && e.radii.y > 0.0f && e.radii.z > 0.0f))
        throw InputError("head: the ellipsoid's radii must be positive");
    HeadMesh m;
    const double pi = 3.14159265358979323846;
    // the poles once each, the rings between them
    auto add = [&](glm::vec3 unit) {
        m.positions.push_back(e.centre + e.radii * unit);
        m.normals.push_back(glm::normalize(unit / e.radii)); // the gradient of sum((p - c)^2 / r^2)
    };
    add(glm::vec3(0.0f, 1.0f, 0.0f));
    for (int i = 1; i < stacks; ++i) {
        double polar = pi * double(i) / double(stacks);
        for (int j = 0; j < slices; ++j) {
            double azimuth = 2.0 * pi * double(j) / double(slices);
            add(glm::vec3(float(std::sin(polar) * std::sin(azimuth)), float(std::cos(polar)),
                          float(std::sin(polar) * std::cos(azimuth))));
        }
    }
    add(glm::vec3(0.0f, -1.0f, 0.0f));
    const uint32_t south = uint32_t(m.positions.size() - 1);
    auto ring = [&](int i, int j) { return uint32_t(1 + (i - 1) * slices + (j % slices)); };
    auto tri = [&](uint32_t a, uint32_t b, uint32_t c) { m.indices.insert(m.indices.end(), {a, b, c}); };
    // azimuth grows from +z towards +x: seen from outside, (pole, j, j + 1) turns counter-clockwise
    for (int j = 0; j < slices; ++j) tri(0, ring(1, j), ring(1, j + 1));
    for (int i = 1; i + 1 < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            tri(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
            tri(ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
        }
    for (int j = 0; j < slices; ++j) tri(south, ring(stacks - 1, j + 1), ring(stacks - 1, j));
    return m;
}

namespace {

// Solves the 6 x 6 system a x = b by Gaussian elimination with partial pivoting; false when singular.
bool solve6(std::array<std::array<double, 7>, 6> a, std::array<double, 6>& x) {
    for (int c = 0; c < 6; ++c) {
        int pivot = c;
        for (int r = c + 1; r < 6; ++r)
            if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
        if (!(std::abs(a[pivot][c]) > 1e-300)) return false;
        std::swap(a[c], a[pivot]);
        for (int r = 0; r < 6; ++r) {
            if (r == c) continue;
            double f = a[r][c] / a[c][c];
            for (int k = c; k < 7; ++k) a[r][k] -= f * a[c][k];
        }
    }
    for (int c = 0; c < 6; ++c) x[c] = a[c][6] / a[c][c];
    return true;
}

} // namespace

std::optional<Ellipsoid> fit_roots_ellipsoid(const StrandSet& hair, float clearance) {
    size_t n = hair.strand_count();
    if (n < 9) return std::nullopt;
    // roots relative to their mean and over their spread, for a well-conditioned system
    glm::dvec3 mean(0.0);
    for (size_t s = 0; s < n; ++s) mean += glm::dvec3(hair.points[hair.strand_start[s]]);
    mean /= double(n);
    double spread = 0.0;
    for (size_t s = 0; s < n; ++s)
        spread = std::max(spread, glm::length(glm::dvec3(hair.points[hair.strand_start[s]]) - mean));
    if (!(spread > 0.0)) return std::nullopt;
    std::array<std::array<double, 7>, 6> normal{};
    for (size_t s = 0; s < n; ++s) {
        glm::dvec3 p = (glm::dvec3(hair.points[hair.strand_start[s]]) - mean) / spread;
        double row[6] = {p.x * p.x, p.y * p.y, p.z * p.z, p.x, p.y, p.z};
        for (int i = 0; i < 6; ++i) {
            for (int j = 0; j < 6; ++j) normal[i][j] += row[i] * row[j];
            normal[i][6] += row[i];
        }
    }
    std::array<double, 6> q{};
    if (!solve6(normal, q)) return std::nullopt;
    double a = q[0], b = q[1], c = q[2];
    if (!(a > 0.0 && b > 0.0 && c > 0.0)) return std::nullopt;
    glm::dvec3 centre(-q[3] / (2.0 * a), -q[4] / (2.0 * b), -q[5] / (2.0 * c));
    double g = 1.0 + q[3] * q[3] / (4.0 * a) + q[4] * q[4] / (4.0 * b) + q[5] * q[5] / (4.0 * c);
    if (!(g > 0.0)) return std::nullopt;
    glm::dvec3 radii(std::sqrt(g / a), std::sqrt(g / b), std::sqrt(g / c));
    centre = mean + spread * centre;
    radii *= spread;
    // no root inside: scale about the centre to the innermost root
    double inner = 1e300;
    for (size_t s = 0; s < n; ++s)
        inner = std::min(inner, glm::length((glm::dvec3(hair.points[hair.strand_start[s]]) - centre) / radii));
    radii *= inner;
    radii -= glm::dvec3(double(clearance));
    double bound = double(bounds_of(hair).radius());
    for (int k = 0; k < 3; ++k)
        if (!(radii[k] >= 0.05 * bound && radii[k] <= 2.0 * bound)) return std::nullopt;
    return Ellipsoid{glm::vec3(centre), glm::vec3(radii)};
}

void check_head(const HeadMesh& head, const std::string& what) {
    if (head.normals.size() != head.positions.size())
        throw InputError(what + ": " + std::to_string(head.normals.size()) + " normals for " +
                         std::to_string(head.positions.size()) + " vertices");
    if (head.indices.size() % 3 != 0)
        throw InputError(what + ": " + std::to_string(head.indices.size()) + " indices is not three a triangle");
    for (size_t i = 0; i < head.positions.size(); ++i) {
        const glm::vec3 &p = head.positions[i], &nrm = head.normals[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw InputError(what + ": vertex " + std::to_string(i + 1) + " has a coordinate that is not finite");
        if (!std::isfinite(nrm.x) || !std::isfinite(nrm.y) || !std::isfinite(nrm.z))
            throw InputError(what + ": the normal of vertex " + std::to_string(i + 1) + " is not finite");
    }
    for (size_t i = 0; i < head.indices.size(); ++i)
        if (head.indices[i] >= head.positions.size())
            throw InputError(what + ": triangle " + std::to_string(i / 3 + 1) + " refers to vertex " +
                             std::to_string(uint64_t(head.indices[i]) + 1) + " of " +
                             std::to_string(head.positions.size()));
    for (int c = 0; c < 3; ++c)
        if (!std::isfinite(head.albedo[c]) || head.albedo[c] < 0.0f || head.albedo[c] > 1.0f)
            throw InputError(what + ": the albedo must be three numbers in [0, 1]");
}

Bounds bounds_of(const HeadMesh& head) {
    Bounds b;
    if (head.positions.empty()) return b;
    b.min = b.max = head.positions[0];
    for (const glm::vec3& p : head.positions) b.min = glm::min(b.min, p), b.max = glm::max(b.max, p);
    return b;
}

size_t open_edges(const HeadMesh& head) {
    std::map<std::pair<uint32_t, uint32_t>, int> uses;
    for (size_t t = 0; t + 2 < head.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e) {
            uint32_t a = head.indices[t + size_t(e)], b = head.indices[t + size_t((e + 1) % 3)];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    size_t open = 0;
    for (const auto& u : uses) open += u.second != 2;
    return open;
}

} // namespace hairshade
