// Visibility pass, the head: each sample it covers keeps the head's normal, the id HS_HEAD_ID in place of
// a strand index, and its position, for the shading pass (hs_head_radiance); picking ignores it (ids < 0).
#include "hs_bindings.glsl"

in vec3 v_world;
in vec3 v_normal;
layout(location = 0) out vec4 o_tangent_strand;
layout(location = 1) out vec4 o_position;

void main() {
    o_tangent_strand = vec4(normalize(v_normal), float(HS_HEAD_ID));
    o_position = vec4(v_world, 1.0);
}
