// Scenes: two colour outputs for the multiple-render-target scene.
#version 450
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_pattern;
void main() {
  out_color = v_color;
  vec2 cell = floor(gl_FragCoord.xy / 6.0);
  float checker = mod(cell.x + cell.y, 2.0);
  out_pattern = vec4(v_color.bgr * (0.5 + 0.5 * checker), 0.5 + 0.25 * checker);
}
