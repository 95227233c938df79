#version 460
// Vertex builtins and draw parameters as flat integer varyings.
layout(location = 0) in vec2 in_position;
layout(location = 0) flat out ivec4 v_ids;
layout(location = 1) flat out int v_draw;
void main() {
  v_ids = ivec4(gl_VertexIndex, gl_InstanceIndex, gl_BaseVertex, gl_BaseInstance);
  v_draw = gl_DrawID;
  gl_Position = vec4(in_position + vec2(gl_InstanceIndex) * 0.25, 0.0, 1.0);
}
