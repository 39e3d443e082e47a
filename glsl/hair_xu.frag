// Shading pass, method xu: the sum over the SRBF lights of L_j I(wo; xi_j, lambda_j) by Xu's approximation.
#include "hair_shade_common.glsl"

struct HsGpuLight {
    vec4 xi_lambda; // unit direction (world), bandwidth lambda
    vec4 radiance;  // RGB amplitude L_j
};
layout(std430, binding = 3) readonly buffer HsLights { HsGpuLight hs_lights[]; };
uniform int u_light_count;
uniform int u_quadrature_intervals; // m of seed §3.2

void main() {
    HsFiber f = hs_fragment_fiber();
    HsFrame fr = hs_fragment_frame();
    vec3 wo = hs_fragment_wo();
    vec3 sum = vec3(0.0);
    for (int j = 0; j < u_light_count; ++j) {
        HsGpuLight l = hs_lights[j];
        sum += hs_shade_srbf_xu(f, fr, wo, l.xi_lambda.xyz, l.xi_lambda.w, l.radiance.rgb, u_lobe_gains,
                                u_quadrature_intervals);
    }
    o_radiance = vec4(sum, 1.0);
}
