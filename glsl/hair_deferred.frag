// Deferred shading pass: one fragment a pixel, whatever the hair's depth. The front strands of the pixel's
// MSAA samples are shaded, at most u_max_shades distinct ones (every sample of a strand shades once a pixel,
// consecutive or not, and the others share it; samples past the limit take the mean of the shaded ones), and the pixel gets the samples' mean;
// samples with no hair see the environment when u_background is 1.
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
    vec3 sum = vec3(0.0);
    int empty = 0, shaded_samples = 0, pending = 0, shades = 0;
    int last_strand = -1;
    vec3 last_radiance = vec3(0.0);
    int shaded_strand[HS_MAX_SHADES];
    vec3 shaded_radiance[HS_MAX_SHADES];
    for (int s = 0; s < u_samples; ++s) {
        vec4 ts = texelFetch(u_visibility_tangent, pixel, s);
        int strand = int(ts.w);
        if (strand < 0) {
            ++empty;
            continue;
        }
        if (strand != last_strand) {
            // a strand already shaded in this pixel (A B A) takes its shade again
            int found = -1;
            for (int k = 0; k < shades; ++k)
                if (shaded_strand[k] == strand) found = k;
            if (found >= 0) {
                last_radiance = shaded_radiance[found];
            } else {
                if (shades == u_max_shades) {
                    ++pending;
                    continue;
                }
                vec3 world = texelFetch(u_visibility_position, pixel, s).xyz;
                last_radiance = hs_hair_radiance(hs_fiber_of(strand), hs_frame_of(strand, ts.xyz), hs_view_direction(world), world);
                shaded_strand[shades] = strand;
                shaded_radiance[shades] = last_radiance;
                ++shades;
            }
            last_strand = strand;
        }
        sum += last_radiance;
        ++shaded_samples;
    }
    if (pending > 0) sum += float(pending) / float(shaded_samples) * sum;
    if (empty > 0 && u_background == 1) sum += float(empty) * hs_background(gl_FragCoord.xy);
    o_radiance = vec4(sum / float(u_samples), 1.0);
}
