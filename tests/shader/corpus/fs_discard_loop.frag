#version 450
// discard inside a loop and inside a function; integer and float outputs; depth.
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
layout(location = 1) out uvec4 ids;
bool reject(vec2 p) {
  if (p.x > 0.75) discard;
  return p.y > 0.9;
}
void main() {
  for (int i = 0; i < 4; ++i)
    if (v_uv.x + float(i) * 0.1 > 1.2) discard;
  if (reject(v_uv)) discard;
  color = vec4(v_uv, 0.0, 1.0);
  ids = uvec4(gl_FragCoord.xy, 7u, 9u);
  gl_FragDepth = v_uv.y;
}
