#version 450
// A dynamic uniform buffer: the values read depend on the dynamic offset of the bind.
layout(set = 0, binding = 7) uniform Dynamic { vec4 rows[16]; } dyn;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() {
  int row = int(gl_FragCoord.y) & 15;
  color = dyn.rows[row] + dyn.rows[15 - row] * v_uv.x + vec4(v_uv, 0.0, 0.0);
}
