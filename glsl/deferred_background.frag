// The deferred image's pixels with no hair in any sample, which a refinement step leaves out of the deferred
// shading (HairRenderer::refine): what hair_deferred.frag writes there, the environment (u_background 1) or 0.
#include "hs_view_background.glsl"

layout(location = 0) out vec4 o_radiance;
uniform int u_samples;
uniform int u_background;

void main() {
    // hair_deferred.frag's sum of u_samples empty samples over u_samples, the same arithmetic
    vec3 sum = u_background == 1 ? float(u_samples) * hs_background(gl_FragCoord.xy) : vec3(0.0);
    o_radiance = vec4(sum / float(u_samples), 1.0);
}
