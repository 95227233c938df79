// Scenes (shader outputs): only an integer output, at location 0 (an R32_UINT attachment):
// the colour's bytes packed with the pixel position.
#version 450
layout(location = 0) in vec4 v_color;
layout(location = 0) out uint out_value;
void main() {
  uvec4 bytes = uvec4(v_color * 255.0);
  uvec2 pixel = uvec2(gl_FragCoord.xy);
  out_value = bytes.r | (bytes.g << 8) | (pixel.x << 16) | (pixel.y << 24);
}
