#version 450
// As fs_discard_call_loop.frag, plus dFdx of the iteration count: shows how long a
// discarded or uncovered (helper) lane keeps iterating. In llvmpipe 22.3 it iterates by
// its own condition (the loop ends when the SIMD vector's exec mask is empty, coverage not
// counted), and so does the translation (once forced helpers out per quad: 9 pixels).
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
bool check(float v) {
  if (v > 0.5 && v_uv.y > 0.4) discard;
  return v > 0.6;
}
void main() {
  int i = 0;
  while (true) {
    if (check(v_uv.x + float(i) * 0.01)) break;
    ++i;
  }
  color = vec4(v_uv, float(i), dFdx(float(i)));
}
