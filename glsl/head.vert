// The head's triangles for the visibility pass: world position and normal to the fragment.
#include "hair_buffers.glsl"

invariant gl_Position; // as the ribbons': one depth test between hair and head

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_world;
out vec3 v_normal;

void main() {
    v_world = a_position;
    v_normal = a_normal;
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
