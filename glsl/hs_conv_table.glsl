// Ren et al. 2010's convolution table (seed §2): layout, coordinates and the per-light lookup, shared by
// the CPU builder (engine/approx/convolution_table.cpp), the C++ mirror and the HS_TABLE shaders.
#ifndef HS_CONV_TABLE_GLSL
#define HS_CONV_TABLE_GLSL
#include "hs_common.glsl"
#include "hs_srbf.glsl"
#include "hs_marschner.glsl"
#include "hs_tables.glsl"

// I_p(w_o; xi, lambda) / (integral of G over the sphere), the light's mean of S_p cos theta_i, per lobe p
// and RGB, for circular fibres with the scene's uniform parameters. The seed's axes are (cos theta_xi,
// cos theta_o, cos(phi_xi - phi_o), 1/lambda); cos theta loses the sign of theta, on which M_p(theta_h)
// depends through alpha_p (docs/seed.md), so the table is over the signed angles, rotated to
//   x: theta_h' = (theta_xi + theta_o) / 2 in [-pi/2, pi/2] (the fast axis: M_p is narrow in it),
//   y: theta_d' = (theta_xi - theta_o) / 2 in [-pi/2, pi/2] (Fresnel, absorption, the TT and TRT fits),
//   z: |phi_xi - phi_o| in [0, pi] (N_p is even in phi for circular fibres),
// each node at a texel centre; and over HS_CT_LAMBDA_NODES bandwidths spaced geometrically from
// HS_CT_LAMBDA_MAX down to HS_CT_LAMBDA_MIN, interpolated linearly in 1/lambda (the seed's fourth axis).
// Sizes chosen by the measured error of the table built from the improved variant (tests/bench/conv_table_study.cpp
// at random points, confirmed on the benchmark image: scripts/reports/convolution_table.md).
const int HS_CT_H_SIZE = 80;
const int HS_CT_D_SIZE = 48;
const int HS_CT_PHI_SIZE = 20;
const int HS_CT_LAMBDA_NODES = 14;
const float HS_CT_LAMBDA_MIN = 0.03f;
const float HS_CT_LAMBDA_MAX = 4.0f;

// Bandwidth of node k (k = 0: the widest).
float hs_ct_lambda_node(int k, int nodes) {
    float t = nodes > 1 ? float(k) / float(nodes - 1) : 0.0f;
    return HS_CT_LAMBDA_MAX * exp(t * log(HS_CT_LAMBDA_MIN / HS_CT_LAMBDA_MAX));
}

// Where one light falls in the table: the texture coordinate of its 3D slice (x, y, z in [0, 1]), the
// two bandwidth nodes around it and the weight of the second (linear in 1/lambda, clamped at the ends).
struct HsCtCoord {
    vec3 uvw;
    int node0;
    int node1;
    float weight;
};

// theta_xi, theta_o signed longitudinal angles; dphi = |phi_xi - phi_o| in [0, pi]; sizes (x, y, z, nodes).
HsCtCoord hs_ct_coord(float theta_xi, float theta_o, float dphi, float lambda, ivec4 sizes) {
    HsCtCoord c;
    float h = 0.5f * (theta_xi + theta_o), d = 0.5f * (theta_xi - theta_o);
    c.uvw = vec3(hs_node_coord(h / HS_PI + 0.5f, sizes.x), hs_node_coord(d / HS_PI + 0.5f, sizes.y),
                 hs_node_coord(dphi / HS_PI, sizes.z));
    int nodes = sizes.w;
    float t = log(HS_CT_LAMBDA_MAX / lambda) / log(HS_CT_LAMBDA_MAX / HS_CT_LAMBDA_MIN) * float(nodes - 1);
    t = clamp(t, 0.0f, float(nodes - 1));
    c.node0 = min(int(floor(t)), max(nodes - 2, 0));
    c.node1 = min(c.node0 + 1, nodes - 1);
    float l0 = hs_ct_lambda_node(c.node0, nodes), l1 = hs_ct_lambda_node(c.node1, nodes);
    c.weight = c.node1 == c.node0 ? 0.0f : clamp((1.0f / lambda - 1.0f / l0) / (1.0f / l1 - 1.0f / l0), 0.0f, 1.0f);
    return c;
}

// The (theta_xi, theta_o, dphi) of a node, the inverse of hs_ct_coord at texel (i, j, k); theta clamped
// to [-pi/2, pi/2] outside the diamond |theta_h'| + |theta_d'| <= pi/2 (a continuous extension there).
vec3 hs_ct_node_angles(int i, int j, int k, ivec4 sizes) {
    float h = (float(i) / float(sizes.x - 1) - 0.5f) * HS_PI;
    float d = (float(j) / float(sizes.y - 1) - 0.5f) * HS_PI;
    float dphi = float(k) / float(sizes.z - 1) * HS_PI;
    return vec3(clamp(h + d, -HS_HALF_PI, HS_HALF_PI), clamp(h - d, -HS_HALF_PI, HS_HALF_PI), dphi);
}

// Whether texel (i, j) of the (theta_h', theta_d') plane is never read: a lookup (|theta_h'| + |theta_d'| <=
// pi/2) reads texels within one cell of it, so the corners beyond are never read (about 40% of the texels; the
// builders leave them 0 and skip their cost).
bool hs_ct_texel_unread(int i, int j, ivec4 sizes) {
    float cell_h = HS_PI / float(sizes.x - 1), cell_d = HS_PI / float(sizes.y - 1);
    float h = (float(i) / float(sizes.x - 1) - 0.5f) * HS_PI, d = (float(j) / float(sizes.y - 1) - 0.5f) * HS_PI;
    return abs(h) + abs(d) > HS_HALF_PI + cell_h + cell_d + 1e-6f;
}

// The z-block of (node, lobe) in the one 3D texture that holds the table: block = node * 3 + lobe.
int hs_ct_block(int node, int lobe) { return node * 3 + lobe; }

// The host samples block `block` of the table with trilinear filtering at uvw (z clamped within the
// block): a GL texture in shaders (glsl/hs_conv_table_gl.glsl), engine/approx/convolution_table.cpp in the
// C++ mirror.
#ifndef __cplusplus
vec3 hs_ct_fetch(int block, vec3 uvw);
#endif

// Lobe p of I(w_o; xi, lambda) from the table: the light's integral times the nodes' interpolated mean.
vec3 hs_ct_lobe(int p, HsCtCoord c, float integral) {
    vec3 a = hs_ct_fetch(hs_ct_block(c.node0, p), c.uvw);
    vec3 b = hs_ct_fetch(hs_ct_block(c.node1, p), c.uvw);
    return integral * mix(a, b, c.weight);
}

// The table's coordinates of one light seen from w_o, both in the fibre frame.
HsCtCoord hs_ct_light_coord(vec3 wo, vec3 xi, float lambda, ivec4 sizes) {
    // |phi_xi - phi_o| from the cross-section projections, one atan
    float c = wo.y * xi.y + wo.z * xi.z, s = wo.y * xi.z - wo.z * xi.y;
    float dphi = (c == 0.0f && s == 0.0f) ? 0.0f : atan(abs(s), c);
    return hs_ct_coord(hs_theta(xi), hs_theta(wo), dphi, lambda, sizes);
}

const ivec4 HS_CT_SIZES = ivec4(HS_CT_H_SIZE, HS_CT_D_SIZE, HS_CT_PHI_SIZE, HS_CT_LAMBDA_NODES);

// All three lobes of I(w_o; xi, lambda) from the table (directions in the fibre frame)   seed §2
HsLobes hs_ct_convolve(vec3 wo, vec3 xi, float lambda) {
    HsCtCoord c = hs_ct_light_coord(wo, xi, lambda, HS_CT_SIZES);
    float integral = hs_srbf_integral(lambda);
    HsLobes l;
    l.R = hs_ct_lobe(0, c, integral);
    l.TT = hs_ct_lobe(1, c, integral);
    l.TRT = hs_ct_lobe(2, c, integral);
    return l;
}

// Radiance from one Gaussian SRBF light of amplitude L by the table: L I(w_o; xi, lambda), gains per
// lobe (a lobe whose gain is 0 is not fetched)   seed §2, Ren et al. 2010 §4
vec3 hs_shade_srbf_table(vec3 wo_fibre, vec3 xi_fibre, float lambda, vec3 L, vec3 gains) {
    HsCtCoord c = hs_ct_light_coord(wo_fibre, xi_fibre, lambda, HS_CT_SIZES);
    float integral = hs_srbf_integral(lambda);
    vec3 sum = vec3(0.0f);
    if (gains.x > 0.0f) sum += gains.x * hs_ct_lobe(0, c, integral);
    if (gains.y > 0.0f) sum += gains.y * hs_ct_lobe(1, c, integral);
    if (gains.z > 0.0f) sum += gains.z * hs_ct_lobe(2, c, integral);
    return L * sum;
}

#endif
