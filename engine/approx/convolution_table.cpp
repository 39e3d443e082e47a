// Builds Ren et al. 2010's convolution table on the CPU and samples it as GL_LINEAR would (the mirror's
// hs_ct_fetch).
#include "approx/convolution_table.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "constants.h"
#include "approx/xu_tables.h"
#include "glsl_mirror.h"
#include "input_error.h"
#include "reference/convolution.h"

namespace hairshade {

namespace {

thread_local const ConvolutionTable* bound_table = nullptr; // the table hs_ct_fetch samples

glm::vec3 texel(const ConvolutionTable& t, int block, int x, int y, int z) {
    size_t i = ((size_t(block) * size_t(t.size.phi) + size_t(z)) * size_t(t.size.d) + size_t(y)) * size_t(t.size.h) +
               size_t(x);
    return {t.texels[3 * i], t.texels[3 * i + 1], t.texels[3 * i + 2]};
}

} // namespace

namespace sl {
// GL_LINEAR over block `block` of the bound table, z clamped within the block (as the shader's texture).
vec3 hs_ct_fetch(int block, vec3 uvw) {
    const ConvolutionTable& t = *bound_table;
    int x0, x1, y0, y1, z0, z1;
    float wx, wy, wz;
    linear_taps(uvw.x, t.size.h, x0, x1, wx);
    linear_taps(uvw.y, t.size.d, y0, y1, wy);
    linear_taps(uvw.z, t.size.phi, z0, z1, wz);
    auto row = [&](int y, int z) { return glm::mix(texel(t, block, x0, y, z), texel(t, block, x1, y, z), wx); };
    glm::vec3 a = glm::mix(row(y0, z0), row(y1, z0), wy);
    glm::vec3 b = glm::mix(row(y0, z1), row(y1, z1), wy);
    return glm::mix(a, b, wz);
}
} // namespace sl

ConvolutionTableSize shader_convolution_table_size() {
    return {sl::HS_CT_H_SIZE, sl::HS_CT_D_SIZE, sl::HS_CT_PHI_SIZE, sl::HS_CT_LAMBDA_NODES};
}

void convolution_table_node_directions(const glm::dvec3& angles, glm::dvec3& wo, glm::dvec3& xi) {
    double theta_xi = angles.x, theta_o = angles.y, dphi = angles.z;
    wo = {std::sin(theta_o), std::cos(theta_o), 0.0};
    xi = {std::sin(theta_xi), std::cos(theta_xi) * std::cos(dphi), std::cos(theta_xi) * std::sin(dphi)};
}

BoundConvolutionTable::BoundConvolutionTable(const ConvolutionTable& table) : previous_(bound_table) {
    bound_table = &table;
}

BoundConvolutionTable::~BoundConvolutionTable() { bound_table = previous_; }

Lobes ConvolutionTable::lookup(const glm::dvec3& wo, const glm::dvec3& xi, double lambda) const {
    BoundConvolutionTable bound(*this);
    glm::ivec4 sizes(size.h, size.d, size.phi, size.nodes);
    sl::HsCtCoord c = sl::hs_ct_light_coord(glm::vec3(wo), glm::vec3(xi), float(lambda), sizes);
    float integral = sl::hs_srbf_integral(float(lambda));
    sl::HsLobes l;
    l.R = sl::hs_ct_lobe(0, c, integral);
    l.TT = sl::hs_ct_lobe(1, c, integral);
    l.TRT = sl::hs_ct_lobe(2, c, integral);
    return sl::lobes_from(l);
}

ConvolutionTable build_convolution_table(const FiberParams& params, ConvolutionTableSource source,
                                         const ConvolutionTableSize& size, int m, int threads) {
    if (size.h < 2 || size.d < 2 || size.phi < 2 || size.nodes < 2)
        throw InputError("every size of the convolution table must be at least 2");
    FiberParams p = params;
    p.eccentricity = 1.0; // circular fibres (seed §2)
    sl::HsFiber f = sl::hs_fiber_from(p);
    ConvolutionTable t;
    t.size = size;
    t.texels.assign(size.texels() * 3, 0.0f);
    glm::ivec4 sizes(size.h, size.d, size.phi, size.nodes);
    const int slices = size.phi * size.nodes; // one work item: every (h, d) texel of a (k, node)
    auto work = [&](int first, int step) {
        for (int s = first; s < slices; s += step) {
            int k = s % size.phi, node = s / size.phi;
            float lambda = sl::hs_ct_lambda_node(node, size.nodes);
            double integral = double(sl::hs_srbf_integral(lambda));
            for (int j = 0; j < size.d; ++j)
                for (int i = 0; i < size.h; ++i) {
                    if (sl::hs_ct_texel_unread(i, j, sizes)) continue; // never looked up: stays 0
                    glm::dvec3 wo, xi;
                    convolution_table_node_directions(glm::dvec3(sl::hs_ct_node_angles(i, j, k, sizes)), wo, xi);
                    Lobes l;
                    if (source == ConvolutionTableSource::XuSeed)
                        l = sl::lobes_from(sl::hs_xu_convolve(f, glm::vec3(wo), glm::vec3(xi), lambda, m));
                    else if (source == ConvolutionTableSource::XuImproved)
                        l = sl::lobes_from(sl::hs_xu_convolve_improved(f, glm::vec3(wo), glm::vec3(xi), lambda));
                    else
                        l = convolve_reference(p, wo, xi, double(lambda)).lobes;
                    for (int lobe = 0; lobe < 3; ++lobe) {
                        int block = sl::hs_ct_block(node, lobe);
                        size_t at = ((size_t(block) * size_t(size.phi) + size_t(k)) * size_t(size.d) + size_t(j)) *
                                        size_t(size.h) +
                                    size_t(i);
                        for (int c = 0; c < 3; ++c) t.texels[3 * at + size_t(c)] = float(l.lobe(lobe)[c] / integral);
                    }
                }
        }
    };
    int n = threads > 0 ? threads : std::max(1, int(std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (int w = 1; w < n; ++w) pool.emplace_back(work, w, n);
    work(0, n);
    for (std::thread& th : pool) th.join();
    return t;
}

} // namespace hairshade
