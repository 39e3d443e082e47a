// Display encoding shared by the shaders and the CPU mirror: exposure, a tone curve, sRGB; and the
// latitude-longitude mapping of environment maps.
#ifndef HS_DISPLAY_GLSL
#define HS_DISPLAY_GLSL
#include "hs_common.glsl"

// Rec. 709 luminance of linear RGB (the weight of a light or a direction in the transmittance view, the
// error view's measure).
float hs_luminance(vec3 c) { return dot(c, vec3(0.2126f, 0.7152f, 0.0722f)); }

const int HS_TONEMAP_CLAMP = 0;    // linear, clipped at 1
const int HS_TONEMAP_REINHARD = 1; // x / (1 + x)
const int HS_TONEMAP_ACES = 2;     // Narkowicz's 2015 rational fit of the ACES reference curve

float hs_tone_curve(float x, int curve) {
    x = max(x, 0.0f);
    if (curve == HS_TONEMAP_REINHARD) return x / (1.0f + x);
    if (curve == HS_TONEMAP_ACES) return clamp(x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
    return min(x, 1.0f);
}

// IEC 61966-2-1 sRGB encoding of a value in [0, 1].
float hs_srgb_encode(float x) {
    return x <= 0.0031308f ? 12.92f * x : 1.055f * pow(x, 1.0f / 2.4f) - 0.055f;
}

// Linear radiance to display-encoded [0, 1]: 2^exposure, the tone curve per channel, sRGB.
vec3 hs_display_encode(vec3 linear, float exposure_stops, int curve) {
    vec3 x = linear * exp2(exposure_stops);
    return vec3(hs_srgb_encode(hs_tone_curve(x.x, curve)), hs_srgb_encode(hs_tone_curve(x.y, curve)),
                hs_srgb_encode(hs_tone_curve(x.z, curve)));
}

// World direction (y up) to latitude-longitude coordinates: u = 0.5 + atan(x, -z) / 2 pi (the map's
// centre looks along -z), v = acos(y) / pi (v = 0 at the zenith, the image's top row).
vec2 hs_equirect_uv(vec3 d) {
    return vec2(0.5f + atan(d.x, -d.z) / HS_TWO_PI, acos(clamp(d.y, -1.0f, 1.0f)) / HS_PI);
}

vec3 hs_equirect_direction(vec2 uv) {
    float phi = (uv.x - 0.5f) * HS_TWO_PI;
    float theta = uv.y * HS_PI;
    return vec3(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
}

#endif
