#version 450
#extension GL_EXT_terminate_invocation : require
// Structured control flow around terminations: a switch with fall-through, a nested loop
// with continue and break, terminateInvocation in a called function, and derivatives of
// values computed by that control flow.
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
void stop_if(float v) {
  if (v > 1.9) terminateInvocation;
}
void main() {
  float acc = 0.0;
  switch (int(v_uv.x * 4.0)) {
    case 0: acc += 0.5;
    case 1: acc += v_uv.y; break;
    case 2: acc -= v_uv.y; break;
    default: acc = 2.0 * v_uv.x;
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (j == i) continue;
      acc += 0.03125 * float(i * j);
      if (acc > 2.5) break;
    }
  }
  stop_if(acc + v_uv.y);
  color = vec4(acc, dFdx(acc), dFdy(acc), fwidth(v_uv.x * acc));
}
