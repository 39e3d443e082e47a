// Display pass: the resolved linear image to 8-bit sRGB through exposure and the tone curve.
#include "hs_bindings.glsl"
#include "hs_display.glsl"

in vec2 v_uv;
layout(location = 0) out vec4 o_display;
layout(binding = HS_UNIT_LINEAR) uniform sampler2D u_linear;
uniform float u_exposure; // stops
uniform int u_tone_curve; // HS_TONEMAP_*

void main() {
    o_display = vec4(hs_display_encode(texelFetch(u_linear, ivec2(gl_FragCoord.xy), 0).rgb, u_exposure, u_tone_curve), 1.0);
}
