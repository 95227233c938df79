#version 450
// The combined sampler with offsets, an explicit LOD with offset, texelFetch,
// textureSize and a gradient sample built from the shader's own derivatives.
layout(set = 0, binding = 0) uniform sampler2D tex;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
layout(location = 1) out ivec4 sizes;
void main() {
  vec4 a = textureOffset(tex, v_uv, ivec2(1, -2));
  vec4 b = textureLodOffset(tex, v_uv, 1.25, ivec2(-3, 2));
  vec4 c = texelFetch(tex, ivec2(v_uv * 31.0), 3);
  vec4 d = textureGrad(tex, v_uv * 0.5, dFdx(v_uv), dFdy(v_uv) * 2.0);
  color = a * 0.25 + b * 0.25 + c * 0.25 + d * 0.25;
  sizes = ivec4(textureSize(tex, 0), textureSize(tex, 4));
}
