// Layout of the precomputed tables (C_k, K^TT_k, K^TRT_k) shared by their CPU builder and every lookup.
#ifndef HS_TABLES_GLSL
#define HS_TABLES_GLSL
#include "hs_common.glsl"

// C_k(lambda', Phi) of seed §3.1, stored divided by the integral of the light's circular Gaussian, so
// that each entry is a mean of |cos^k((Phi - phi)/2)| in [0, 1]. Axes: the light's azimuthal width
// sigma' = kappa'^{-1/2}, as t = (2/pi) atan(sigma') in [0, 1]; and |Phi| in [0, pi]. Sizes chosen by
// the measured interpolation error (tests/bench/table_study.cpp, docs/measurements.md).
const int HS_CK_SIGMA_SIZE = 48;
const int HS_CK_PHI_SIZE = 96;
const int HS_CK_ORDERS = 7;

// K^TT_k(eta, theta_d) and K^TRT_k(eta, theta_d), k = 0, 2, 4 (seed §3.3, §3.4). The eta axis covers
// eta* of every eccentricity in range, the theta_d axis [0, HS_K_THETA_MAX].
const int HS_K_ETA_SIZE = 48;
const int HS_K_THETA_SIZE = 64;
const float HS_K_ETA_MIN = 1.05f;
const float HS_K_ETA_MAX = 2.85f;
const float HS_K_THETA_MAX = 1.5533430f; // 89 degrees

// Texture coordinate of a parameter in [0, 1] on a table whose nodes sit at the texel centres.
float hs_node_coord(float t, int size) {
    return (0.5f + clamp(t, 0.0f, 1.0f) * float(size - 1)) / float(size);
}

// Table coordinates of the C_k lookup for concentration kappa' and azimuth Phi.
vec2 hs_ck_coord(float kappa, float phi) {
    float t = (2.0f / HS_PI) * atan(1.0f, sqrt(max(kappa, 0.0f)));
    return vec2(hs_node_coord(t, HS_CK_SIGMA_SIZE), hs_node_coord(abs(hs_wrap(phi)) / HS_PI, HS_CK_PHI_SIZE));
}

// Table coordinates of the K lookups for eta and theta_d.
vec2 hs_k_coord(float eta, float theta_d) {
    return vec2(hs_node_coord((eta - HS_K_ETA_MIN) / (HS_K_ETA_MAX - HS_K_ETA_MIN), HS_K_ETA_SIZE),
                hs_node_coord(abs(theta_d) / HS_K_THETA_MAX, HS_K_THETA_SIZE));
}

// The host samples the tables with linear filtering at these coordinates: GL textures in shaders,
// engine/approx/xu_tables.cpp in the C++ mirror.
#ifndef __cplusplus
float hs_table_C(int k, vec2 uv);
vec4 hs_table_C4(int group, vec2 uv); // C_{4 group + 1} .. C_{4 group + 4} (0 past k = 6)
vec3 hs_table_K_TT(vec2 uv);
vec3 hs_table_K_TRT(vec2 uv);
#endif

#endif
