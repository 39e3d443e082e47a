// The environment map behind the hair: each pixel's view ray looked up in the latitude-longitude map.
#include "hs_bindings.glsl"
#include "hs_display.glsl"

in vec2 v_uv;
layout(location = 0) out vec4 o_radiance;
layout(binding = HS_UNIT_ENVIRONMENT) uniform sampler2D u_environment; // linear RGB, latitude-longitude
uniform mat4 u_inverse_view_projection;
uniform vec3 u_camera_forward;
uniform int u_orthographic;

void main() {
    vec3 direction = u_camera_forward;
    if (u_orthographic == 0) {
        vec4 far_point = u_inverse_view_projection * vec4(2.0 * v_uv - 1.0, 1.0, 1.0);
        vec4 near_point = u_inverse_view_projection * vec4(2.0 * v_uv - 1.0, -1.0, 1.0);
        direction = normalize(far_point.xyz / far_point.w - near_point.xyz / near_point.w);
    }
    o_radiance = vec4(textureLod(u_environment, hs_equirect_uv(direction), 0.0).rgb, 1.0);
}
