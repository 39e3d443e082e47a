// Builds the convolution table on the GPU (engine/render/convolution_table_texture.cpp): one fragment a
// texel of every (theta_h', theta_d', phi, node), by Xu's closed form (the improved variant's with
// HS_XU_IMPROVED, else the seed's at HS_XU_M intervals), the three lobes in three targets.
// The target is 2D, HS_CT_H_SIZE HS_CT_PHI_SIZE wide (x = k HS_CT_H_SIZE + i) and HS_CT_D_SIZE
// HS_CT_LAMBDA_NODES high (y = node HS_CT_D_SIZE + j), so that llvmpipe's tiles spread over its threads.
#include "hs_bindings.glsl"
#include "hs_tables_gl.glsl"
#include "hs_xu.glsl"
#include "hs_conv_table_gl.glsl"

layout(std140, binding = HS_BINDING_FIBER) uniform HsFiberBlock { HsFiber u_fiber; };
uniform int u_quadrature_intervals;
#ifndef HS_XU_M
#define HS_XU_M u_quadrature_intervals
#endif

layout(location = 0) out vec4 o_R;
layout(location = 1) out vec4 o_TT;
layout(location = 2) out vec4 o_TRT;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    int i = p.x % HS_CT_H_SIZE, k = p.x / HS_CT_H_SIZE, j = p.y % HS_CT_D_SIZE, node = p.y / HS_CT_D_SIZE;
    if (hs_ct_texel_unread(i, j, HS_CT_SIZES)) { // never looked up: 0, as the CPU builder leaves it
        o_R = o_TT = o_TRT = vec4(0.0);
        return;
    }
    vec3 a = hs_ct_node_angles(i, j, k, HS_CT_SIZES); // theta_xi, theta_o, dphi
    vec3 wo = vec3(sin(a.y), cos(a.y), 0.0);
    vec3 xi = vec3(sin(a.x), cos(a.x) * cos(a.z), cos(a.x) * sin(a.z));
    float lambda = hs_ct_lambda_node(node, HS_CT_LAMBDA_NODES);
    HsFiber f = u_fiber;
    f.eccentricity = 1.0; // the table is for circular fibres
#ifdef HS_XU_IMPROVED
    HsLobes l = hs_xu_convolve_improved(f, wo, xi, lambda);
#else
    HsLobes l = hs_xu_convolve(f, wo, xi, lambda, HS_XU_M);
#endif
    float inverse = 1.0 / hs_srbf_integral(lambda);
    o_R = vec4(l.R * inverse, 0.0);
    o_TT = vec4(l.TT * inverse, 0.0);
    o_TRT = vec4(l.TRT * inverse, 0.0);
}
