#version 450
// gl_FragCoord (x, y, z and w = interpolated 1/w) and gl_FrontFacing; scaled by powers of
// two only, so the values are exact whatever the compiler does with the arithmetic.
layout(location = 0) out vec4 out_color;
void main() {
  out_color = vec4(gl_FragCoord.x * (1.0 / 128.0), gl_FragCoord.y * (1.0 / 64.0), gl_FragCoord.z,
                   gl_FrontFacing ? gl_FragCoord.w * 0.5 : 0.25);
}
