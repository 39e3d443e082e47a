// Picking: the front strand ids of four MSAA samples a pixel (from u_first_sample) out of the visibility
// target, -1 where a sample sees no hair or lies past the last sample (HairRenderer::strands_in_disc); with
// u_channel 1 the samples' points along their strands instead (the position target's w: samples_in_disc).
#include "hs_bindings.glsl"

layout(binding = HS_UNIT_VISIBILITY_TANGENT) uniform sampler2DMS u_visibility_tangent; // xyz tangent, w strand (-1: no hair)
layout(binding = HS_UNIT_VISIBILITY_POSITION) uniform sampler2DMS u_visibility_position; // w: the point along the strand
uniform int u_first_sample;
uniform int u_samples;
uniform int u_channel; // 0: strand ids, 1: points along the strands
layout(location = 0) out vec4 o_ids;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 ids = vec4(-1.0);
    for (int k = 0; k < 4; ++k) {
        int s = u_first_sample + k;
        if (s < u_samples)
            ids[k] = u_channel == 1 ? texelFetch(u_visibility_position, pixel, s).w : texelFetch(u_visibility_tangent, pixel, s).w;
    }
    o_ids = ids;
}
