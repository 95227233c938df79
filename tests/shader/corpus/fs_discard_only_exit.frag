#version 450
// A loop that some pixels leave only through a discard, plus dFdx of the iteration
// count: the translation keeps loops as they are (a discarded or uncovered lane iterates
// by its own condition, as llvmpipe 22.3 does, whose loop ends when no lane of the SIMD
// vector is still in it, coverage not counted), so such a lane runs into lavapipe's loop
// limit in both stages.
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() {
  int i = 0;
  while (true) {
    ++i;
    if (v_uv.x > 0.8) {
      if (i > 10) discard;
    } else if (float(i) * 0.02 > v_uv.y) {
      break;
    }
  }
  color = vec4(v_uv, float(i), dFdx(float(i)));
}
