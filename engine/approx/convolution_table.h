// Ren et al. 2010's convolution table (seed §2): I_p(w_o; xi, lambda) of circular fibres with uniform
// parameters over the axes of glsl/hs_conv_table.glsl, built on the CPU from Xu's closed form or the
// reference's integrator, and looked up by the shader's code (the C++ mirror).
#pragma once
#include <vector>

#include <glm/vec3.hpp>

#include "approx/xu.h"
#include "lobes.h"
#include "scattering/fiber_params.h"

namespace hairshade {

// Nodes along theta_h', theta_d', |phi_xi - phi_o| and the bandwidths (the shader's are HS_CT_*).
struct ConvolutionTableSize {
    int h = 0, d = 0, phi = 0, nodes = 0;
    size_t texels() const { return size_t(h) * size_t(d) * size_t(phi) * size_t(nodes) * 3; }
    bool operator==(const ConvolutionTableSize& o) const {
        return h == o.h && d == o.d && phi == o.phi && nodes == o.nodes;
    }
};
ConvolutionTableSize shader_convolution_table_size(); // HS_CT_H_SIZE, ...

// m of the xu closed form the renderer's table is built from (tests/bench/conv_table_study.cpp).
constexpr int kConvolutionTableIntervals = 4;

enum class ConvolutionTableSource {
    XuSeed,     // glsl/hs_xu.glsl's hs_xu_convolve at m intervals (xu.variant seed's closed form)
    XuImproved, // glsl/hs_xu_improved.glsl's hs_xu_convolve_improved (xu.variant improved, the default; no m)
    Reference,  // engine/reference/convolution.h's adaptive quadrature of the exact model (slow)
};
// The table the renderer builds for xu.variant v: from that variant's closed form.
constexpr ConvolutionTableSource table_source_of(XuVariant v) {
    return v == XuVariant::Improved ? ConvolutionTableSource::XuImproved : ConvolutionTableSource::XuSeed;
}

struct ConvolutionTable {
    ConvolutionTableSize size;
    // RGB floats of I_p / (integral of G), x (theta_h') fastest, then y (theta_d'), then z = block x phi +
    // k with block = node x 3 + lobe: the layout of the one 3D texture (width h, height d, depth
    // phi x nodes x 3).
    std::vector<float> texels;

    // I(w_o; xi, lambda) per lobe by the shader's lookup (hs_ct_light_coord, hs_ct_lobe) on this table;
    // directions in the fibre frame.
    Lobes lookup(const glm::dvec3& wo, const glm::dvec3& xi, double lambda) const;
};

// While alive, the C++ mirror's hs_ct_fetch (and so sl::hs_shade_srbf_table, sl::hs_ct_convolve) samples
// `table` on this thread.
class BoundConvolutionTable {
public:
    explicit BoundConvolutionTable(const ConvolutionTable& table);
    ~BoundConvolutionTable();
    BoundConvolutionTable(const BoundConvolutionTable&) = delete;
    BoundConvolutionTable& operator=(const BoundConvolutionTable&) = delete;

private:
    const ConvolutionTable* previous_;
};

// Builds the table for p with its eccentricity taken as 1 (the table is for circular fibres), on
// `threads` threads (0: the hardware's). Throws InputError when a size is below 2.
ConvolutionTable build_convolution_table(const FiberParams& p, ConvolutionTableSource source,
                                         const ConvolutionTableSize& size = shader_convolution_table_size(),
                                         int quadrature_intervals = kConvolutionTableIntervals, int threads = 0);

// The directions a node stands for, in the fibre frame: w_o = (sin theta_o, cos theta_o, 0), xi at
// azimuth dphi from it.
void convolution_table_node_directions(const glm::dvec3& angles, glm::dvec3& wo, glm::dvec3& xi);

} // namespace hairshade
