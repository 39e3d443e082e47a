// Deferred shading pass: one fragment a pixel, whatever the hair's depth. The front strands of the pixel's
// MSAA samples are shaded, at most u_max_shades distinct ones (each strand once a pixel, its samples
// consecutive or not (A B A) sharing the shade; samples past the limit take the mean of the shaded ones),
// and the pixel gets the samples' mean; samples with no hair see the environment when u_background is 1.
// Samples of the head (HS_HEAD_ID) are shaded as one more "strand": hs_head_radiance at the first of them.
#include "hs_bindings.glsl"
#include "hair_radiance.glsl"
#include "hs_display.glsl"

layout(location = 0) out vec4 o_radiance;
layout(binding = HS_UNIT_VISIBILITY_TANGENT) uniform sampler2DMS u_visibility_tangent;   // xyz tangent, w strand (-1: no hair)
layout(binding = HS_UNIT_VISIBILITY_POSITION) uniform sampler2DMS u_visibility_position; // xyz world position
uniform int u_samples;
uniform int u_max_shades;                  // 1 .. u_samples
uniform int u_background;                  // add the environment behind uncovered samples
layout(binding = HS_UNIT_ENVIRONMENT) uniform sampler2D u_environment;
uniform mat4 u_inverse_view_projection;
uniform vec2 u_viewport;

vec3 hs_background(vec2 pixel) {
    vec3 direction = u_camera_forward;
    if (u_orthographic == 0) {
        vec2 ndc = 2.0 * pixel / u_viewport - 1.0;
        vec4 far_point = u_inverse_view_projection * vec4(ndc, 1.0, 1.0);
        vec4 near_point = u_inverse_view_projection * vec4(ndc, -1.0, 1.0);
        direction = normalize(far_point.xyz / far_point.w - near_point.xyz / near_point.w);
    }
    return textureLod(u_environment, hs_equirect_uv(direction), 0.0).rgb;
}

const int HS_MAX_SHADES = 32; // render.samples' limit

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    // the distinct strands of the samples (the first u_max_shades of them), the first sample of each and
    // how many samples each covers; then one shade each, in a loop of its own so that the pixels of a SIMD
    // block shade together however their samples are ordered
    int strand_of[HS_MAX_SHADES];
    int first_sample[HS_MAX_SHADES];
    int covered[HS_MAX_SHADES];
    int empty = 0, pending = 0, shades = 0;
    int last_strand = -1, last_shade = -1;
    for (int s = 0; s < u_samples; ++s) {
        int strand = int(texelFetch(u_visibility_tangent, pixel, s).w); // a strand, HS_HEAD_ID or HS_NO_HAIR_ID
        if (strand == HS_NO_HAIR_ID) {
            ++empty;
            continue;
        }
        if (strand != last_strand) {
            last_strand = strand;
            last_shade = -1;
            for (int k = 0; k < shades; ++k)
                if (strand_of[k] == strand) last_shade = k; // A B A: A's shade again
            if (last_shade < 0 && shades < u_max_shades) {
                strand_of[shades] = strand;
                first_sample[shades] = s;
                covered[shades] = 0;
                last_shade = shades++;
            }
        }
        if (last_shade >= 0) ++covered[last_shade];
        else ++pending;
    }
    vec3 sum = vec3(0.0);
    int shaded_samples = 0;
    for (int k = 0; k < shades; ++k) {
        int s = first_sample[k];
        vec3 tangent = texelFetch(u_visibility_tangent, pixel, s).xyz;
        vec3 world = texelFetch(u_visibility_position, pixel, s).xyz;
        int strand = strand_of[k];
        vec3 shade;
        if (strand == HS_HEAD_ID) { // the head's samples share one shade, as a strand's do
            shade = hs_head_radiance(normalize(tangent), world);
        } else {
            shade = hs_hair_radiance(hs_fiber_of(strand), hs_frame_of(strand, tangent), hs_view_direction(world), world);
        }
        sum += float(covered[k]) * shade;
        shaded_samples += covered[k];
    }
    if (pending > 0) sum += float(pending) / float(shaded_samples) * sum;
    if (empty > 0 && u_background == 1) sum += float(empty) * hs_background(gl_FragCoord.xy);
    o_radiance = vec4(sum / float(u_samples), 1.0);
}
