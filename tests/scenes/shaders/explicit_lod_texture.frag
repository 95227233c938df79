// Scenes: the LOD given by the shader, through one combined image sampler: textureLod with
// a LOD that varies across the surface and between the pixels of a quad, textureGrad with
// stretched gradients (not the quad's own), and texture() with a bias.
#version 450
layout(set = 0, binding = 0) uniform sampler2D u_texture;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 out_color;
void main() {
  vec4 by_lod = textureLod(u_texture, v_uv, fract(v_uv.x * 0.37) * 4.0 + mod(gl_FragCoord.x, 2.0));
  vec4 by_grad = textureGrad(u_texture, v_uv, dFdx(v_uv) * vec2(3.0, 0.5), dFdy(v_uv) * vec2(0.25, 2.0));
  vec4 by_bias = texture(u_texture, v_uv, 0.7);
  out_color = by_lod * 0.375 + by_grad * 0.375 + by_bias * 0.25;
}
