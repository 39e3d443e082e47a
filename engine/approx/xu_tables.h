// Precomputed tables of Xu's approximation: C_k(lambda', Phi) (seed §3.1) and K^TT_k, K^TRT_k (eta, theta_d)
// (seed §3.3, §3.4), their direct (untabulated) values, and GL_LINEAR-style sampling for the CPU mirror.
//
// Resolutions (glsl/hs_tables.glsl) were chosen by the interpolation error measured at cell centres
// against direct integration (tests/bench/table_study.cpp; docs/measurements.md has its table): C_k 48 x 96 x 7
// (worst 2.6e-3 on means in [0, 1]) and K 48 x 64 (worst 1.0% for TT, 2.9% for TRT, of the lobe's
// K_0, up to theta_d = 85 degrees).
#pragma once
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace hairshade {

struct XuTables {
    // C_k means, texture layout: sigma fastest, then Phi, then k (a 2D array texture of HS_CK_ORDERS layers).
    std::vector<float> ck;
    // (K_0, K_2, K_4), eta fastest, then theta_d (2D RGB textures).
    std::vector<glm::vec3> k_tt;
    std::vector<glm::vec3> k_trt;
    // xu's improved variant (glsl/hs_xu_improved.glsl): R's least-squares coefficients on the K grid, c_0 .. c_3
    // then c_4, c_5, 0, 0 (two layers of eta fastest, then theta_d); the von Mises partial mass V(kappa, x)
    // on the C_k grid (sigma fastest, then x).
    std::vector<glm::vec4> r_fit;
    std::vector<float> vm_partial;
};

// Builds every table (about 0.11 s on one core; see the benchmark).
XuTables build_xu_tables();

// The process-wide tables, built on first use, thread-safe.
const XuTables& xu_tables();

// Parameter values at table nodes.
double ck_kappa_at_node(int i); // concentration kappa' (infinite at i = 0)
double ck_phi_at_node(int j);   // |Phi| in [0, pi]
double k_eta_at_node(int i);
double k_theta_at_node(int j);

// Direct values: the mean of |cos((Phi - phi)/2)|^k under the circular Gaussian of concentration kappa
// (kappa = INFINITY gives the point value), and (K_0, K_2, K_4) by quadrature.
double ck_direct(int k, double kappa, double phi);
glm::dvec3 k_tt_direct(double eta, double theta_d);
glm::dvec3 k_trt_direct(double eta, double theta_d);
// R's coefficients c_0 .. c_5 of F(x) ~ sum_j c_j x^j fitted by least squares to the exact N_R = x F(x) / 4 over
// phi in [0, pi] (x = cos(phi/2)) at (eta, theta_d); and V(kappa, x) of glsl/hs_xu_improved.glsl by quadrature.
void r_fit_direct(double eta, double theta_d, double c[6]);
double vm_partial_direct(double kappa, double x);

// Linear filtering with texel-centred nodes and clamp-to-edge, as GL_LINEAR samples a texture.
float sample_ck(const XuTables& t, int k, glm::vec2 uv);
// Texel-centre linear filtering on one axis with clamp-to-edge, as GL_LINEAR does: the two texel indices
// and the weight of the second (the CPU mirrors' lookups).
void linear_taps(float u, int size, int& i0, int& i1, float& w);
glm::vec3 sample_k(const std::vector<glm::vec3>& table, glm::vec2 uv);

} // namespace hairshade
