// The head in the density volume: the inside fraction of every voxel, by crossings of rows along x.
#include <algorithm>
#include <cmath>

#include "hair/density_volume.h"

namespace hairshade {

std::vector<float> head_inside_fraction(const HeadMesh& head, glm::ivec3 dims, glm::vec3 origin, float voxel) {
    std::vector<float> fraction(size_t(dims.x) * size_t(dims.y) * size_t(dims.z), 0.0f);
    if (head.empty() || dims.x < 1 || dims.y < 1 || dims.z < 1) return fraction;
    constexpr int kSub = 2; // rows a voxel along y and along z
    const int rows_y = dims.y * kSub, rows_z = dims.z * kSub;
    const double sub = double(voxel) / kSub;
    // row (j, k) runs along x at y = origin.y + (j + 0.5 + jitter) sub, z likewise
    const double jitter_y = 0.0123456789, jitter_z = -0.0234567891;
    auto row_y = [&](int j) { return double(origin.y) + (double(j) + 0.5 + jitter_y) * sub; };
    auto row_z = [&](int k) { return double(origin.z) + (double(k) + 0.5 + jitter_z) * sub; };
    std::vector<std::vector<float>> crossings(size_t(rows_y) * size_t(rows_z));
    for (size_t t = 0; t + 2 < head.indices.size(); t += 3) {
        glm::dvec3 a(head.positions[head.indices[t]]), b(head.positions[head.indices[t + 1]]),
            c(head.positions[head.indices[t + 2]]);
        double y0 = std::min({a.y, b.y, c.y}), y1 = std::max({a.y, b.y, c.y});
        double z0 = std::min({a.z, b.z, c.z}), z1 = std::max({a.z, b.z, c.z});
        int j0 = std::max(0, int(std::ceil((y0 - origin.y) / sub - 0.5 - jitter_y)));
        int j1 = std::min(rows_y - 1, int(std::floor((y1 - origin.y) / sub - 0.5 - jitter_y)));
        int k0 = std::max(0, int(std::ceil((z0 - origin.z) / sub - 0.5 - jitter_z)));
        int k1 = std::min(rows_z - 1, int(std::floor((z1 - origin.z) / sub - 0.5 - jitter_z)));
        // the triangle projected on (y, z): barycentric weights of the row's point
        double det = (b.y - a.y) * (c.z - a.z) - (c.y - a.y) * (b.z - a.z);
        if (det == 0.0) continue; // edge-on to the rows: crossed by none
        for (int j = j0; j <= j1; ++j)
            for (int k = k0; k <= k1; ++k) {
                double py = row_y(j), pz = row_z(k);
                double wb = ((py - a.y) * (c.z - a.z) - (c.y - a.y) * (pz - a.z)) / det;
                double wc = ((b.y - a.y) * (pz - a.z) - (py - a.y) * (b.z - a.z)) / det;
                double wa = 1.0 - wb - wc;
                if (wa < 0.0 || wb < 0.0 || wc < 0.0) continue;
                crossings[size_t(j) + size_t(rows_y) * size_t(k)].push_back(float(wa * a.x + wb * b.x + wc * c.x));
            }
    }
    const float weight = 1.0f / float(kSub * kSub);
    for (int k = 0; k < rows_z; ++k)
        for (int j = 0; j < rows_y; ++j) {
            std::vector<float>& xs = crossings[size_t(j) + size_t(rows_y) * size_t(k)];
            if (xs.size() < 2) continue;
            std::sort(xs.begin(), xs.end());
            size_t voxel_row = size_t(dims.x) * (size_t(j / kSub) + size_t(dims.y) * size_t(k / kSub));
            for (size_t i = 0; i + 1 < xs.size(); i += 2) {
                // inside over [xs[i], xs[i + 1]], in voxel units along x
                float u0 = (xs[i] - origin.x) / voxel, u1 = (xs[i + 1] - origin.x) / voxel;
                int first = std::max(0, int(std::floor(u0))), last = std::min(dims.x - 1, int(std::floor(u1)));
                for (int x = first; x <= last; ++x) {
                    float overlap = std::min(u1, float(x + 1)) - std::max(u0, float(x));
                    if (overlap > 0.0f) fraction[voxel_row + size_t(x)] += weight * overlap;
                }
            }
        }
    for (float& f : fraction) f = std::min(f, 1.0f);
    return fraction;
}

} // namespace hairshade
