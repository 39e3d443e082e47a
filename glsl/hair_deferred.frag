// Deferred shading pass: one fragment a pixel, whatever the hair's depth. The front strands of the pixel's
// MSAA samples are shaded, at most u_max_shades distinct ones (each strand once a pixel, its samples
// consecutive or not (A B A) sharing the shade; samples past the limit take the mean of the shaded ones),
// and the pixel gets the samples' mean; samples with no hair see the environment when u_background is 1.
// Samples of the head (HS_HEAD_ID) are shaded as one more "strand": hs_head_radiance at the first of them.
#include "hs_bindings.glsl"
#include "hair_radiance.glsl"
#include "hs_display.glsl"
#include "hs_pixel_shades.glsl"
#include "hs_view_background.glsl"

layout(location = 0) out vec4 o_radiance;
layout(binding = HS_UNIT_VISIBILITY_TANGENT) uniform sampler2DMS u_visibility_tangent;   // xyz tangent, w strand (-1: no hair)
layout(binding = HS_UNIT_VISIBILITY_POSITION) uniform sampler2DMS u_visibility_position; // xyz world position
uniform int u_samples;
uniform int u_max_shades;                  // 1 .. u_samples
uniform int u_background;                  // add the environment behind uncovered samples
void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    // the distinct strands of the samples (the head counts as one), then one shade each, in a loop of its own
    // so that the pixels of a SIMD block shade together however their samples are ordered
    HsPixelShades p = hs_pixel_shades(u_visibility_tangent, pixel, u_samples, u_max_shades);
    vec3 sum = vec3(0.0);
    int shaded_samples = 0;
    for (int k = 0; k < p.shades; ++k) {
        int s = p.first_sample[k];
        vec3 tangent = texelFetch(u_visibility_tangent, pixel, s).xyz;
        vec4 position_point = texelFetch(u_visibility_position, pixel, s);
        vec3 world = position_point.xyz;
        int strand = p.strand_of[k];
        vec3 shade;
        if (strand == HS_HEAD_ID) { // the head's samples share one shade, as a strand's do
            shade = hs_head_radiance(normalize(tangent), world);
        } else {
            shade = hs_hair_radiance(hs_fiber_at(strand, position_point.w), hs_frame_of(strand, tangent), hs_view_direction(world), world);
        }
        sum += float(p.covered[k]) * shade;
        shaded_samples += p.covered[k];
    }
    if (p.pending > 0) sum += float(p.pending) / float(shaded_samples) * sum;
    if (p.empty > 0 && u_background == 1) sum += float(p.empty) * hs_background(gl_FragCoord.xy);
    o_radiance = vec4(sum / float(u_samples), 1.0);
}
