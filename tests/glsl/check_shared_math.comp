// Compile check of the shared math as GLSL 4.30: every entry point of glsl/ called once.
#include "../../glsl/hs_xu.glsl"
#include "../../glsl/hs_srbf.glsl"
#include "../../glsl/hs_tables_gl.glsl"
#include "../../glsl/hs_density_gl.glsl"

layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { vec4 result[]; };

void main() {
    HsFiber f;
    f.eta = 1.55f;
    f.alpha_R = -0.13f;
    f.beta_R = 0.13f;
    f.sigma_a = vec3(0.4f, 0.7f, 1.3f);
    f.eccentricity = 0.9f;
    f.w_c = 0.26f;
    f.delta_eta = 0.3f;
    f.k_G = 1.0f;
    f.delta_h_M = 0.5f;
    vec3 wi = normalize(vec3(0.1f, -0.9f, 0.2f));
    vec3 wo = normalize(vec3(0.05f, 0.9f, 0.1f));
    HsLobes s = hs_marschner(wi, wo, f);
    HsLobes x = hs_xu_convolve(f, wo, wi, 0.4f, 4);
    float c = hs_srbf_convolution(wi, 0.3f, wo, 0.5f) + hs_srbf(wi, wo, 0.3f) + hs_srbf_integral(0.3f);
    result[0] = vec4(s.R + s.TT + s.TRT, c);
    result[1] = vec4(x.R + x.TT + x.TRT, 0.0f);
    HsDensityGrid g = hs_density_grid(vec3(-1.0f), 0.1f);
    float t = hs_transmittance(g, vec3(0.2f), wo, hs_srbf_cone_half_angle(0.4f), 0.8f, HS_SHADOW_MAX_STEPS);
    float tau = hs_optical_depth(g, vec3(0.2f), wo, 0.0f, HS_SHADOW_MAX_STEPS, 1e30f);
    result[2] = vec4(t, tau, hs_grid_uvw(vec3(0.2f), vec3(-1.0f), vec3(16.0f), 0.125f).x, 0.0f);
}
