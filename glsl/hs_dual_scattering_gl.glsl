// GLSL side of the dual-scattering table lookup declared in hs_dual_scattering.glsl: a GL texture sampled with GL_LINEAR.
#ifndef HS_DUAL_SCATTERING_GL_GLSL
#define HS_DUAL_SCATTERING_GL_GLSL
#include "hs_tables_gl.glsl"
#include "hs_dual_scattering.glsl"
#include "hs_bindings.glsl"

// HS_DS_THETA_SIZE x sigma_size texels (the fit tables' sigma_a nodes, u_xu_fit_axes), 2 layers RGBA
// (engine/render/fibre_block.cpp uploads it).
layout(binding = HS_UNIT_DUAL_SCATTERING) uniform sampler2DArray hs_tex_dual;

vec4 hs_table_ds(HsFiber f, vec2 uv, int layer) { return texture(hs_tex_dual, vec3(uv, float(layer))); }

#endif
