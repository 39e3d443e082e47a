// GLSL side of the table lookups declared in hs_tables.glsl: GL textures sampled with GL_LINEAR.
#ifndef HS_TABLES_GL_GLSL
#define HS_TABLES_GL_GLSL
#include "hs_tables.glsl"
#include "hs_bindings.glsl"

layout(binding = HS_UNIT_TABLE_C) uniform sampler2DArray hs_tex_C; // HS_CK_SIGMA_SIZE x HS_CK_PHI_SIZE, one layer per k
layout(binding = HS_UNIT_TABLE_K_TT) uniform sampler2D hs_tex_K_TT; // HS_K_ETA_SIZE x HS_K_THETA_SIZE, RGB = (K_0, K_2, K_4)
layout(binding = HS_UNIT_TABLE_K_TRT) uniform sampler2D hs_tex_K_TRT;

float hs_table_C(int k, vec2 uv) { return texture(hs_tex_C, vec3(uv, float(k))).r; }
vec3 hs_table_K_TT(vec2 uv) { return texture(hs_tex_K_TT, uv).rgb; }
vec3 hs_table_K_TRT(vec2 uv) { return texture(hs_tex_K_TRT, uv).rgb; }

#endif
