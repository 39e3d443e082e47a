// Row work: the shades the deferred pass gives each pixel (its distinct front strands, at most u_max_shades), the measure of what a refinement step over a band costs (HairRenderer::row_shades).
#include "hs_bindings.glsl"
#include "hs_pixel_shades.glsl"

layout(binding = HS_UNIT_VISIBILITY_TANGENT) uniform sampler2DMS u_visibility_tangent; // xyz tangent, w strand (-1: no hair)
uniform int u_samples;
uniform int u_max_shades;
layout(location = 0) out float o_shades;

void main() {
    o_shades = float(hs_pixel_shades(u_visibility_tangent, ivec2(gl_FragCoord.xy), u_samples, u_max_shades).shades);
}
