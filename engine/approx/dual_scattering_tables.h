// Per-edit tables of Zinke et al. 2008's averaged attenuations, shifts and spreads (glsl/hs_dual_scattering.glsl)
// over |theta_d| and sigma_a, built on the CPU through the mirror, and the node values the mirror's lookups filter.
#pragma once
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scattering/fiber_params.h"

namespace hairshade {

struct DualScatteringTables {
    int sigma_first = 0; // the first node of the fit tables' fixed sigma_a grid (xu_fit_sigma_nodes)
    int sigma_size = 0;
    // |theta_d| fastest (HS_DS_THETA_SIZE), then sigma_a, then the layer (2): a 2D array texture, RGBA
    std::vector<glm::vec4> texels;
};

// Builds the table for p and strands whose sigma_a scales lie in [scale_min, scale_max]: the same sigma_a
// nodes as build_xu_fit_tables, so that both share the shader's u_xu_fit_axes.
DualScatteringTables build_dual_scattering_tables(const FiberParams& p, const glm::vec3& scale_min = glm::vec3(1.0f),
                                                  const glm::vec3& scale_max = glm::vec3(1.0f));

} // namespace hairshade
