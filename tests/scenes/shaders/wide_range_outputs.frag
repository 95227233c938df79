// Scenes (attachment formats): four colour outputs from one interpolated colour, three of
// them outside [0,1] so float formats keep what UNORM formats clamp; a pipeline with fewer
// attachments ignores the outputs it has no attachment for.
#version 450
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_stretched;
layout(location = 2) out vec4 out_position;
layout(location = 3) out vec4 out_signed;
void main() {
  out_color = v_color;
  out_stretched = vec4(v_color.bgr * 1.5 - 0.25, v_color.a);
  out_position = vec4(gl_FragCoord.xy / 37.0, v_color.r * v_color.g * 3.0, 0.25 + v_color.a);
  out_signed = vec4(v_color.gbr * 4.0 - 1.0, 1.0 - 2.0 * v_color.a);
}
