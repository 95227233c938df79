// Scenes (R32_UINT): the colour at location 0 and, at location 1, an integer packing the
// colour's bytes with the pixel position. (The layer needs a float colour at location 0;
// an integer output there makes it hand the pass to the driver.)
#version 450
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
layout(location = 1) out uint out_value;
void main() {
  out_color = v_color;
  uvec4 bytes = uvec4(v_color * 255.0);
  uvec2 pixel = uvec2(gl_FragCoord.xy);
  out_value = bytes.r | (bytes.g << 8) | (bytes.b << 16) | ((pixel.x ^ pixel.y) << 24);
}
