// Builds the dual-scattering table of glsl/hs_dual_scattering.glsl and defines the mirror's node values (memoised per thread).
#include "approx/dual_scattering_tables.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include "approx/xu_fit_tables.h"
#include "glsl_mirror.h"

namespace hairshade {

namespace {

sl::HsFiber fibre_of(const sl::XuFitKey& k, const glm::vec3& sigma_a) {
    sl::HsFiber f{};
    f.eta = k.eta;
    f.alpha_R = 0.0f; // the nodes hold shifts and widths in units of alpha_R, beta_R
    f.beta_R = 1.0f;
    f.sigma_a = sigma_a;
    f.eccentricity = 1.0f; // circular fibres: the table ignores eccentricity
    f.w_c = k.w_c;
    f.delta_eta = k.delta_eta;
    f.k_G = k.k_G;
    f.delta_h_M = k.delta_h_M;
    return f;
}

// Three sigma_a nodes at once, one a channel; out[c] = {layer 0, layer 1}.
void nodes(const sl::XuFitKey& k, int j, const glm::vec3& sigma, glm::vec4 out[3][2]) {
    sl::HsDualNode n = sl::hs_ds_node(fibre_of(k, sigma), sl::hs_ds_theta_at(j));
    for (int c = 0; c < 3; ++c) {
        out[c][0] = glm::vec4(n.a_f[c], n.width_f[c], n.a_b[c], n.shift_f[c]);
        out[c][1] = glm::vec4(n.shift_b[c], n.width_b[c], 0.0f, 0.0f);
    }
}

} // namespace

namespace sl {

glm::vec4 dual_scattering_node(const XuFitKey& key, int j, int i, int layer) {
    struct Memo {
        bool valid = false;
        XuFitKey key{};
        std::unordered_map<uint64_t, glm::vec4> values[2];
    };
    thread_local Memo memo;
    if (!memo.valid || !(memo.key == key)) {
        memo.values[0].clear();
        memo.values[1].clear();
        memo.key = key;
        memo.valid = true;
    }
    uint64_t id = uint64_t(j) + 64u * uint64_t(i);
    auto it = memo.values[layer].find(id);
    if (it != memo.values[layer].end()) return it->second;
    glm::vec4 v[3][2];
    nodes(key, j, glm::vec3(hs_fit_sigma_at(i)), v);
    memo.values[0].emplace(id, v[0][0]);
    memo.values[1].emplace(id, v[0][1]);
    return v[0][layer];
}

} // namespace sl

DualScatteringTables build_dual_scattering_tables(const FiberParams& p, const glm::vec3& scale_min,
                                                  const glm::vec3& scale_max) {
    DualScatteringTables t;
    glm::ivec2 range = xu_fit_sigma_nodes(p, scale_min, scale_max);
    t.sigma_first = range.x;
    t.sigma_size = range.y;
    sl::XuFitKey key = sl::hs_xu_fit_key(sl::hs_fiber_from(p));
    const int nt = sl::HS_DS_THETA_SIZE, ns = t.sigma_size;
    t.texels.assign(size_t(nt) * ns * 2, glm::vec4(0.0f));
    for (int i = 0; i < ns; i += 3) {
        int count = std::min(3, ns - i);
        glm::vec3 sigma;
        for (int c = 0; c < 3; ++c) sigma[c] = sl::hs_fit_sigma_at(t.sigma_first + i + std::min(c, count - 1));
        for (int j = 0; j < nt; ++j) {
            glm::vec4 v[3][2];
            nodes(key, j, sigma, v);
            for (int c = 0; c < count; ++c)
                for (int l = 0; l < 2; ++l) t.texels[(size_t(l) * ns + size_t(i + c)) * nt + size_t(j)] = v[c][l];
        }
    }
    return t;
}

} // namespace hairshade
