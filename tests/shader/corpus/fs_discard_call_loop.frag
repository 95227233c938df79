#version 450
// A loop that ends through a discard inside a called function for some pixels: the
// translation must stop the discarded lane's loop as llvmpipe does (a killed lane leaves
// the loop; it must not loop forever).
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
  color = vec4(v_uv, float(i), 1.0);
}
