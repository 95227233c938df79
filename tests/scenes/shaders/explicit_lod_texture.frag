// Scenes: explicit-LOD sampling of one combined image sampler: textureLod with a LOD that
// varies across the surface and between the pixels of a quad, and textureGrad with
// stretched gradients (not the quad's own).
#version 450
layout(set = 0, binding = 0) uniform sampler2D u_texture;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 out_color;
void main() {
  vec4 by_lod = textureLod(u_texture, v_uv, fract(v_uv.x * 0.37) * 4.0 + mod(gl_FragCoord.x, 2.0));
  vec4 by_grad = textureGrad(u_texture, v_uv, dFdx(v_uv) * vec2(3.0, 0.5), dFdy(v_uv) * vec2(0.25, 2.0));
  out_color = mix(by_lod, by_grad, 0.5);
}
