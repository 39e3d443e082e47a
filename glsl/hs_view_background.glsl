// The environment behind a pixel of the deferred image (hair_deferred.frag, deferred_background.frag): the
// pixel's view ray looked up in the latitude-longitude map, the same code for both so that they agree bit for bit.
#ifndef HS_VIEW_BACKGROUND_GLSL
#define HS_VIEW_BACKGROUND_GLSL
// hair_buffers.glsl: u_camera_forward, u_orthographic
#include "hair_buffers.glsl"
#include "hs_display.glsl"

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

#endif
