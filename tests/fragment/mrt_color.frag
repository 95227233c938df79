#version 450
// Eight colour outputs from the two varyings (swizzled and scaled, some outside [0, 1]),
// so every attachment of a multiple-render-target pass gets different values. Multiplies
// by powers of two and swizzles only: exact, no contraction question.
layout(location = 0) in vec4 v_color;
layout(location = 1) flat in vec4 v_flat;
layout(location = 0) out vec4 out0;
layout(location = 1) out vec4 out1;
layout(location = 2) out vec4 out2;
layout(location = 3) out vec4 out3;
layout(location = 4) out vec4 out4;
layout(location = 5) out vec4 out5;
layout(location = 6) out vec4 out6;
layout(location = 7) out vec4 out7;
void main() {
  out0 = v_color;
  out1 = v_flat;
  out2 = v_color.bgra;
  out3 = v_flat.wzyx * 2.0;
  out4 = v_color.gbar * 0.5;
  out5 = v_flat.yxwz;
  out6 = v_color.argb * 4.0;
  out7 = v_flat * 0.25;
}
