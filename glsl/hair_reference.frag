// Shading pass, method reference: the exact model summed over a slice of the environment's directions
// (the passes add up with blending; each direction carries its radiance times its solid angle).
#include "hair_shade_common.glsl"

struct HsGpuDirection {
    vec4 direction; // unit, world
    vec4 radiance;  // RGB radiance x solid angle
};
layout(std430, binding = 4) readonly buffer HsDirections { HsGpuDirection hs_directions[]; };
uniform int u_direction_first;
uniform int u_direction_count;

void main() {
    HsFiber f = hs_fragment_fiber();
    HsFrame fr = hs_fragment_frame();
    vec3 wo = hs_fragment_wo();
    vec3 sum = vec3(0.0);
    for (int k = u_direction_first; k < u_direction_first + u_direction_count; ++k) {
        HsGpuDirection d = hs_directions[k];
        sum += hs_shade_direction_exact(f, fr, wo, d.direction.xyz, d.radiance.rgb, u_lobe_gains);
    }
    o_radiance = vec4(sum, 1.0);
}
