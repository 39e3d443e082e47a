// Per-edit tables of Xu's light-independent TT and TRT fits (glsl/hs_xu_fits.glsl) over |theta_d|, sigma_a and
// cos 2 phi_h, built on the CPU through the mirror, and the node values the mirror's lookups filter.
#pragma once
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scattering/fiber_params.h"

namespace hairshade {

struct XuFitTables {
    int sigma_first = 0; // the first node of the fixed sigma_a grid the table holds
    int sigma_size = 0;
    int cos2_size = 1;            // 1 for circular fibres
    std::vector<glm::vec2> split; // TRT's theta_d split per layer (hs_fit_trt_split), u_xu_fit_split
    // theta_d fastest, then sigma_a, then cos 2 phi_h (TRT): texture layout (TT 2D RG, TRT 2D array RGBA)
    std::vector<glm::vec2> tt;
    std::vector<glm::vec2> tt_improved; // xu's improved variant: (a', s), the same layout
    std::vector<glm::vec4> trt;
    std::vector<glm::vec4> trt_improved; // xu's improved variant: the same fit through the exact energy
};

// The nodes of the fixed sigma_a grid covering every channel of p.sigma_a times the strand scales in
// [scale_min, scale_max] (per channel): x = first node, y = count (at least 2).
glm::ivec2 xu_fit_sigma_nodes(const FiberParams& p, const glm::vec3& scale_min, const glm::vec3& scale_max);

// Builds the tables for p and strands whose sigma_a scales lie in [scale_min, scale_max].
XuFitTables build_xu_fit_tables(const FiberParams& p, const glm::vec3& scale_min = glm::vec3(1.0f),
                                const glm::vec3& scale_max = glm::vec3(1.0f));

} // namespace hairshade
