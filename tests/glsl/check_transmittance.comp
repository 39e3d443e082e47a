// The march of glsl/hs_transmittance.glsl on the GPU for a list of queries (tests/gpu/test_transmittance_gpu.cpp).
#include "../../glsl/hs_density_gl.glsl"

layout(local_size_x = 64) in;
// per query: (x, cone half-angle), (direction, steps), (uvw, level) of a direct lookup
layout(std430, binding = 0) readonly buffer Queries { vec4 queries[]; };
layout(std430, binding = 1) writeonly buffer Results { vec4 results[]; };
uniform vec3 density_origin;
uniform float density_voxel;
uniform float extinction;
uniform int query_count;

void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= query_count) return;
    vec4 a = queries[3 * i], b = queries[3 * i + 1], c = queries[3 * i + 2];
    HsDensityGrid g = hs_density_grid(density_origin, density_voxel);
    vec3 x = vec3(a.x, a.y, a.z), d = vec3(b.x, b.y, b.z);
    float tau = hs_optical_depth(g, x, d, a.w, int(b.w), 3.0e38f);
    float t = hs_transmittance(g, x, d, a.w, extinction, int(b.w));
    results[i] = vec4(tau, t, hs_density_lod(vec3(c.x, c.y, c.z), c.w), g.max_level);
}
