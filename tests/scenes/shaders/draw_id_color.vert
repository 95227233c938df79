// Scenes: pos_color.vert with the colour darkened by gl_DrawID (0, 1, 2, 3 -> x1, x0.75,
// x0.5, x0.25), so an image shows which draw of a multi-draw or indirect draw made a pixel.
#version 450
#extension GL_ARB_shader_draw_parameters : require
layout(location = 0) in vec3 in_position;
layout(location = 1) in vec4 in_color;
layout(location = 0) out vec4 v_color;
void main() {
  v_color = vec4(in_color.rgb * (1.0 - 0.25 * float(gl_DrawIDARB % 4)), in_color.a);
  gl_Position = vec4(in_position, 1.0);
}
