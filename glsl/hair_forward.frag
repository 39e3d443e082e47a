// Forward shading pass (the comparison path): each strand fragment that passes the depth test is shaded.
#include "hair_radiance.glsl"

in vec3 v_world;
in vec3 v_tangent;
flat in int v_strand;
in float v_point;
layout(location = 0) out vec4 o_radiance;

void main() {
    o_radiance = vec4(hs_hair_radiance(hs_fiber_at(v_strand, v_point), hs_frame_of(v_strand, v_tangent), hs_view_direction(v_world), v_world), 1.0);
}
