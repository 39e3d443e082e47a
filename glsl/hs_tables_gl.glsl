// GLSL side of the table lookups declared in hs_tables.glsl and hs_xu_fits.glsl: GL textures sampled with GL_LINEAR.
#ifndef HS_TABLES_GL_GLSL
#define HS_TABLES_GL_GLSL
#include "hs_tables.glsl"
#include "hs_bindings.glsl"

layout(binding = HS_UNIT_TABLE_C) uniform sampler2DArray hs_tex_C; // HS_CK_SIGMA_SIZE x HS_CK_PHI_SIZE, one layer per k
layout(binding = HS_UNIT_TABLE_K_TT) uniform sampler2D hs_tex_K_TT; // HS_K_ETA_SIZE x HS_K_THETA_SIZE, RGB = (K_0, K_2, K_4)
layout(binding = HS_UNIT_TABLE_K_TRT) uniform sampler2D hs_tex_K_TRT;

layout(binding = HS_UNIT_TABLE_C4) uniform sampler2DArray hs_tex_C4; // the same, k = 1 .. 4 and 5, 6 as RGBA layers

float hs_table_C(int k, vec2 uv) { return texture(hs_tex_C, vec3(uv, float(k))).r; }
vec4 hs_table_C4(int group, vec2 uv) { return texture(hs_tex_C4, vec3(uv, float(group))); }
vec3 hs_table_K_TT(vec2 uv) { return texture(hs_tex_K_TT, uv).rgb; }
vec3 hs_table_K_TRT(vec2 uv) { return texture(hs_tex_K_TRT, uv).rgb; }

#include "hs_xu_fits.glsl"
#include "hs_xu_improved.glsl"

// xu's improved variant: R's coefficients (K grid, 2 RGBA layers), the von Mises partial mass (the C_k grid: the
// third channel of hs_tex_C4's second layer) and the improved TT and TRT nodes (the fit tables' layouts).
layout(binding = HS_UNIT_TABLE_R_FIT) uniform sampler2DArray hs_tex_R_fit;
layout(binding = HS_UNIT_XU_FIT_TT_IMPROVED) uniform sampler2D hs_tex_xu_TT_improved;
layout(binding = HS_UNIT_XU_FIT_TRT_IMPROVED) uniform sampler2DArray hs_tex_xu_TRT_improved;
vec4 hs_table_R_fit(int group, vec2 uv) { return texture(hs_tex_R_fit, vec3(uv, float(group))); }
float hs_table_vm_partial(vec2 uv) { return texture(hs_tex_C4, vec3(uv, 1.0)).z; } // C4's free channel
vec2 hs_table_xu_TT_improved(HsFiber f, vec2 uv) { return texture(hs_tex_xu_TT_improved, uv).rg; }
vec4 hs_table_xu_TRT_improved(HsFiber f, vec2 uv, int layer) {
    return texture(hs_tex_xu_TRT_improved, vec3(uv, float(layer)));
}

// The per-edit fit tables (engine/render/fibre_block.cpp uploads them): HS_FIT_THETA_SIZE x sigma_size texels,
// TT as RG (amplitude, width), TRT as RGBA (b1, e2, width_c, phi*) with one layer per cos 2 phi_h node.
layout(binding = HS_UNIT_XU_FIT_TT) uniform sampler2D hs_tex_xu_TT;
layout(binding = HS_UNIT_XU_FIT_TRT) uniform sampler2DArray hs_tex_xu_TRT;
uniform vec3 u_xu_fit_axes; // sigma_first, sigma_size, cos2_size
uniform vec2 u_xu_fit_split[HS_FIT_COS2_SIZE]; // hs_fit_trt_split of each layer

HsFitAxes hs_xu_fit_axes(HsFiber f) { return HsFitAxes(u_xu_fit_axes.x, u_xu_fit_axes.y, u_xu_fit_axes.z); }
vec2 hs_xu_fit_split(HsFiber f, int layer) { return u_xu_fit_split[layer]; }
vec2 hs_table_xu_TT(HsFiber f, vec2 uv) { return texture(hs_tex_xu_TT, uv).rg; }
vec4 hs_table_xu_TRT(HsFiber f, vec2 uv, int layer) { return texture(hs_tex_xu_TRT, vec3(uv, float(layer))); }

#endif
