#version 450
// Points of varying size: pos_color.vert's inputs, gl_PointSize from the vertex index
// (sizes 1 to 7.5 in half-pixel steps, some fractional).
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 0) out vec4 out_color;

void main() {
  gl_Position = vec4(in_position, 1.0);
  gl_PointSize = 1.0 + 0.5 * float(gl_VertexIndex % 14) + 0.125 * float(gl_VertexIndex % 3);
  out_color = in_color;
}
