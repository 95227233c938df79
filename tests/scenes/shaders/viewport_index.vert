// Scenes (ViewportIndex): pos_color.vert plus gl_ViewportIndex per triangle of a list
// (the same for its three vertices): 0..3 in turn, then 17 and -3, which lavapipe clamps
// to viewport 0 (draw_clamp_viewport_idx).
#version 450
#extension GL_ARB_shader_viewport_layer_array : require
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 0) out vec4 v_color;
void main() {
  v_color = in_color;
  gl_Position = vec4(in_position, 1.0);
  int k = (gl_VertexIndex / 3) % 6;
  gl_ViewportIndex = k < 4 ? k : (k == 4 ? 17 : -3);
}
