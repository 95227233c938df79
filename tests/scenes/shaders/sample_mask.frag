// Scenes (shader outputs): the vertex colour, and gl_SampleMask without bit 0 on a
// pattern of pixels (one sample per pixel: those fragments are dropped, depth included).
#version 450
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
void main() {
  out_color = v_color;
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  gl_SampleMask[0] = ((pixel.x ^ (pixel.y >> 1)) & 3) == 0 ? 0x6 : -1;
}
