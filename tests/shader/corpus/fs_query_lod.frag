#version 450
// textureQueryLod through the trilinear combined sampler (binding 0) and the nearest-mip
// separate sampler (bindings 4 + 5), compared with native (the translation needs both
// samplers' state: FragmentWrapperOptions::samplers); without that state it is refused
// (Unsupported.TextureQueryLodWithoutSamplerState). Coordinates scaled so that the scene
// spans magnification to the smallest level.
layout(set = 0, binding = 0) uniform sampler2D tex;
layout(set = 0, binding = 4) uniform texture2D image;
layout(set = 0, binding = 5) uniform sampler smp;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
layout(location = 1) out vec4 more;
void main() {
  vec2 a = textureQueryLod(tex, v_uv * 2.0);
  vec2 b = textureQueryLod(sampler2D(image, smp), v_uv * 0.25);
  color = vec4(a, b);
  more = vec4(textureQueryLod(tex, v_uv * 16.0), textureQueryLod(sampler2D(image, smp), v_uv * 40.0));
}
