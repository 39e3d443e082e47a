// One triangle that covers the viewport, with the pixel's [0, 1] coordinates (y up, as GL's window).
out vec2 v_uv;
void main() {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    v_uv = p;
    gl_Position = vec4(2.0 * p - 1.0, 1.0, 1.0); // at the far plane, behind every strand
}
