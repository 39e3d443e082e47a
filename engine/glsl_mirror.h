// The shader math of glsl/ compiled as C++17 over GLM: the CPU mirror that tests run (DESIGN §6).
// Its types live in an anonymous namespace (one copy per translation unit), so they never cross a
// .cpp boundary: engine interfaces take FiberParams and return Lobes instead.
#pragma once
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "lobes.h"
#include "scattering/fiber_params.h"

namespace hairshade::sl {

// Host side of the table lookups hs_tables.glsl declares for GLSL (defined in approx/xu_tables.cpp).
float hs_table_C(int k, glm::vec2 uv);
glm::vec4 hs_table_C4(int group, glm::vec2 uv);
glm::vec3 hs_table_K_TT(glm::vec2 uv);
glm::vec3 hs_table_K_TRT(glm::vec2 uv);
glm::vec4 hs_table_R_fit(int group, glm::vec2 uv);
float hs_table_vm_partial(glm::vec2 uv);
// Host side of the convolution table's lookup hs_conv_table.glsl declares (approx/convolution_table.cpp).
glm::vec3 hs_ct_fetch(int block, glm::vec3 uvw);

// What the per-edit fit tables of glsl/hs_xu_fits.glsl depend on besides the node (sigma_a is the node's).
struct XuFitKey {
    float eta, eccentricity, w_c, delta_eta, k_G, delta_h_M;
    bool operator==(const XuFitKey& o) const {
        return eta == o.eta && eccentricity == o.eccentricity && w_c == o.w_c && delta_eta == o.delta_eta &&
               k_G == o.k_G && delta_h_M == o.delta_h_M;
    }
};
// The tables' node values (approx/xu_fit_tables.cpp): TT (amplitude, width) at node (theta j, sigma i);
// TRT (b1, e2, width_c, phi*) at node (j, i, cos 2 phi_h layer l of cos2_size).
glm::vec2 xu_fit_node_TT(const XuFitKey& key, int j, int i);
glm::vec2 xu_fit_node_TT_improved(const XuFitKey& key, int j, int i); // xu's improved variant: (a', s)
glm::vec4 xu_fit_node_TRT_improved(const XuFitKey& key, int j, int i, int l, int cos2_size);
glm::vec4 xu_fit_node_TRT(const XuFitKey& key, int j, int i, int l, int cos2_size);
// The dual-scattering table's node values (approx/dual_scattering_tables.cpp): layer 0 (a_f, width_f, a_b,
// shift_f), layer 1 (shift_b, width_b, 0, 0) at node (|theta_d| j, sigma i).
glm::vec4 dual_scattering_node(const XuFitKey& key, int j, int i, int layer);
// The mirror's fit tables: the whole sigma grid (nodes 0 .. kMirrorFitSigmaSize - 1), no table to build.
constexpr int kMirrorFitSigmaSize = 4096;

namespace {
using namespace glm;
#define HS_OUT(T) T&
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-variable"
#include "hs_srbf.glsl"
#include "hs_xu.glsl"
#include "hs_xu_improved.glsl"
#include "hs_shading.glsl"
#include "hs_dual_scattering.glsl"
#include "hs_display.glsl"
#include "hs_conv_table.glsl"

// GL_LINEAR's taps on one axis of `size` texel-centred nodes, clamped to the edge.
inline void hs_linear_taps(float u, int size, int& i0, int& i1, float& w) {
    float x = u * float(size) - 0.5f;
    float fl = std::floor(x);
    w = x - fl;
    i0 = std::min(std::max(int(fl), 0), size - 1);
    i1 = std::min(std::max(int(fl) + 1, 0), size - 1);
}

inline XuFitKey hs_xu_fit_key(const HsFiber& f) {
    return XuFitKey{f.eta, f.eccentricity, f.w_c, f.delta_eta, f.k_G, f.delta_h_M};
}

// Host side of hs_xu_fits.glsl's table lookups: the node values, filtered as GL_LINEAR filters the GPU's.
HsFitAxes hs_xu_fit_axes(HsFiber f) {
    return HsFitAxes{0.0f, float(kMirrorFitSigmaSize), f.eccentricity != 1.0f ? float(HS_FIT_COS2_SIZE) : 1.0f};
}

vec2 hs_xu_fit_split(HsFiber f, int layer) {
    int n = int(hs_xu_fit_axes(f).cos2_size);
    return hs_fit_trt_split(n > 1 ? hs_eta_star(f.eta, f.eccentricity, hs_fit_cos2_at(layer, n)) : f.eta);
}

// GL_LINEAR over a table of nx x sigma nodes whose values node(x, y) computes (the memoised node functions).
template <class V, class Node>
V hs_mirror_bilinear(vec2 uv, int nx, Node node) {
    int x0, x1, y0, y1;
    float wx, wy;
    hs_linear_taps(uv.x, nx, x0, x1, wx);
    hs_linear_taps(uv.y, kMirrorFitSigmaSize, y0, y1, wy);
    V a = mix(node(x0, y0), node(x1, y0), wx);
    V b = mix(node(x0, y1), node(x1, y1), wx);
    return mix(a, b, wy);
}

vec2 hs_table_xu_TT(HsFiber f, vec2 uv) {
    XuFitKey k = hs_xu_fit_key(f);
    return hs_mirror_bilinear<vec2>(uv, HS_FIT_THETA_SIZE, [&](int x, int y) { return xu_fit_node_TT(k, x, y); });
}

vec2 hs_table_xu_TT_improved(HsFiber f, vec2 uv) {
    XuFitKey k = hs_xu_fit_key(f);
    return hs_mirror_bilinear<vec2>(uv, HS_FIT_THETA_SIZE,
                                    [&](int x, int y) { return xu_fit_node_TT_improved(k, x, y); });
}

vec4 hs_table_xu_TRT(HsFiber f, vec2 uv, int layer) {
    XuFitKey k = hs_xu_fit_key(f);
    int n = int(hs_xu_fit_axes(f).cos2_size);
    return hs_mirror_bilinear<vec4>(uv, HS_FIT_THETA_SIZE,
                                    [&](int x, int y) { return xu_fit_node_TRT(k, x, y, layer, n); });
}

vec4 hs_table_xu_TRT_improved(HsFiber f, vec2 uv, int layer) {
    XuFitKey k = hs_xu_fit_key(f);
    int n = int(hs_xu_fit_axes(f).cos2_size);
    return hs_mirror_bilinear<vec4>(uv, HS_FIT_THETA_SIZE,
                                    [&](int x, int y) { return xu_fit_node_TRT_improved(k, x, y, layer, n); });
}

vec4 hs_table_ds(HsFiber f, vec2 uv, int layer) {
    XuFitKey k = hs_xu_fit_key(f);
    return hs_mirror_bilinear<vec4>(uv, HS_DS_THETA_SIZE,
                                    [&](int x, int y) { return dual_scattering_node(k, x, y, layer); });
}

inline float radians_of(double degrees) { return float(degrees * 0.017453292519943295); }

// FiberParams (degrees, double) to the shader's HsFiber (radians, float).
inline HsFiber hs_fiber_from(const FiberParams& p) {
    HsFiber f;
    f.eta = float(p.eta);
    f.alpha_R = radians_of(p.alpha_R_deg);
    f.beta_R = radians_of(p.beta_R_deg);
    f.sigma_a = vec3(float(p.sigma_a[0]), float(p.sigma_a[1]), float(p.sigma_a[2]));
    f.eccentricity = float(p.eccentricity);
    f.w_c = radians_of(p.w_c_deg);
    f.delta_eta = float(p.delta_eta);
    f.k_G = float(p.k_G);
    f.delta_h_M = float(p.delta_h_M);
    return f;
}

inline Lobes lobes_from(const HsLobes& l) {
    Lobes out;
    out.R = glm::dvec3(l.R);
    out.TT = glm::dvec3(l.TT);
    out.TRT = glm::dvec3(l.TRT);
    return out;
}
#pragma GCC diagnostic pop
} // namespace
} // namespace hairshade::sl
