// Hair strands as camera-facing ribbons pulled from the point buffer: vertex 2p + s is side s of point p,
// and an index buffer joins consecutive points' vertex pairs into two triangles a segment, so that the
// vertex cache shades each point's pair once for both of its segments.
#include "hair_buffers.glsl"

invariant gl_Position; // the depth pre-pass and the shading pass must produce the same depths

out vec3 v_world;
out vec3 v_tangent;
flat out int v_strand;
out float v_point; // the point index within the strand (0 at the root), interpolated along the segment

void main() {
    HsGpuPoint p = hs_points[gl_VertexID >> 1];
    float side_sign = (gl_VertexID & 1) == 1 ? 1.0 : -1.0;
    vec3 position = p.position_radius.xyz;
    vec3 tangent = p.tangent_strand.xyz;
    vec3 to_eye = u_orthographic == 1 ? -u_camera_forward : u_camera_position - position;
    vec3 side = cross(tangent, to_eye);
    float len = length(side);
    // a strand pointing at the eye: any side will do, the ribbon is edge-on
    side = len > 1e-12 * length(to_eye) ? side / len : normalize(cross(tangent, abs(tangent.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0)));
    vec3 world = position + side * (side_sign * p.position_radius.w * u_width_scale);
    v_world = world;
    v_tangent = tangent;
    v_strand = int(p.tangent_strand.w);
    v_point = float((gl_VertexID >> 1) - int(hs_strands[v_strand].major_axis.w));
    gl_Position = u_view_projection * vec4(world, 1.0);
}
