// Tex3D: one trilinear sample of the volume per fragment, blended over what is behind.
#version 450

layout(set = 0, binding = 0) uniform Frame {
  mat4 view_proj;
  vec4 params;
} frame;
layout(set = 0, binding = 1) uniform sampler3D volume;

layout(location = 0) in vec3 in_texcoord;
layout(location = 0) out vec4 out_color;

void main() {
  vec4 s = texture(volume, in_texcoord);
  out_color = vec4(s.rgb, s.a * frame.params.x);
}
