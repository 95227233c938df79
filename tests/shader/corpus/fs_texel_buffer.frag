#version 450
// A uniform texel buffer (R8G8B8A8_UNORM) fetched at per-pixel and flat indices.
layout(set = 0, binding = 6) uniform samplerBuffer texels;
layout(location = 0) flat in int v_index;
layout(location = 1) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() {
  int i = (int(gl_FragCoord.x) + v_index) & 63;
  color = texelFetch(texels, i) + texelFetch(texels, int(v_uv.x * 63.0)) * v_uv.y;
  color.w = float(textureSize(texels));
}
