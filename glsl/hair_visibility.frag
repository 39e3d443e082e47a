// Visibility pass (the depth pre-pass of the deferred path): each sample keeps its front strand's
// tangent, strand index, position and point along the strand (w) for the shading pass.
in vec3 v_world;
in vec3 v_tangent;
flat in int v_strand;
in float v_point;
layout(location = 0) out vec4 o_tangent_strand;
layout(location = 1) out vec4 o_position;

void main() {
    o_tangent_strand = vec4(normalize(v_tangent), float(v_strand));
    o_position = vec4(v_world, v_point);
}
