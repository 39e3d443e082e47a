// GLSL side of the convolution table's lookup declared in hs_conv_table.glsl: one 3D texture, GL_LINEAR.
#ifndef HS_CONV_TABLE_GL_GLSL
#define HS_CONV_TABLE_GL_GLSL
#include "hs_conv_table.glsl"
#include "hs_bindings.glsl"

// HS_CT_H_SIZE x HS_CT_D_SIZE x (HS_CT_PHI_SIZE x 3 HS_CT_LAMBDA_NODES), RGB: block b = node x 3 + lobe
// in z slices b HS_CT_PHI_SIZE .. (b + 1) HS_CT_PHI_SIZE - 1 (engine/render/convolution_table_texture.cpp)
layout(binding = HS_UNIT_CONV_TABLE) uniform sampler3D hs_tex_conv_table;

// hs_ct_coord keeps uvw.z within [0.5, size - 0.5] / size, so no block bleeds into the next.
vec3 hs_ct_fetch(int block, vec3 uvw) {
    return texture(hs_tex_conv_table, vec3(uvw.xy, (float(block) + uvw.z) / float(3 * HS_CT_LAMBDA_NODES))).rgb;
}

#endif
