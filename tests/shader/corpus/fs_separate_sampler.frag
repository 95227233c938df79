#version 450
// A separate sampled image and sampler combined in the shader: implicit LOD (rewritten
// to quad gradients), an explicit LOD and an explicit gradient.
layout(set = 0, binding = 4) uniform texture2D image;
layout(set = 0, binding = 5) uniform sampler smp;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() {
  vec4 a = texture(sampler2D(image, smp), v_uv * 2.0);
  vec4 b = textureLod(sampler2D(image, smp), v_uv, 2.5);
  vec4 c = textureGrad(sampler2D(image, smp), v_uv, vec2(0.01, 0.0), vec2(0.0, 0.03));
  color = a * 0.5 + b * 0.25 + c * 0.25;
}
