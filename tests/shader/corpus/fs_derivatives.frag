#version 450
// Derivatives (all variants) of smooth, noperspective and flat inputs; gl_FragCoord.
layout(location = 0) in vec2 v_uv;
layout(location = 1) noperspective in vec3 v_lin;
layout(location = 2) flat in int v_id;
layout(location = 0) out vec4 color;
void main() {
  vec2 a = dFdx(v_uv) + dFdxFine(v_uv) + dFdxCoarse(v_uv);
  vec2 b = dFdy(v_uv) + dFdyFine(v_uv) + dFdyCoarse(v_uv);
  float c = fwidth(v_lin.x) + fwidthFine(v_lin.y) + fwidthCoarse(v_lin.z);
  color = vec4(a * 16.0, b.x * 16.0 + c, float(v_id) + gl_FragCoord.x * 0.001);
}
