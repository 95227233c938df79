#version 450
// Every attribute straight to a flat varying, so fetch conversions are compared exactly.
layout(location = 0) in vec4 a0;
layout(location = 1) in vec4 a1;
layout(location = 2) in vec4 a2;
layout(location = 3) in vec4 a3;
layout(location = 4) in vec4 a4;
layout(location = 5) in vec4 a5;
layout(location = 6) in vec4 a6;
layout(location = 7) in vec4 a7;
layout(location = 8) in ivec4 i0;
layout(location = 9) in ivec4 i1;
layout(location = 10) in uvec4 u0;
layout(location = 11) in uvec4 u1;
layout(location = 0) flat out vec4 o0;
layout(location = 1) flat out vec4 o1;
layout(location = 2) flat out vec4 o2;
layout(location = 3) flat out vec4 o3;
layout(location = 4) flat out vec4 o4;
layout(location = 5) flat out vec4 o5;
layout(location = 6) flat out vec4 o6;
layout(location = 7) flat out vec4 o7;
layout(location = 8) flat out ivec4 oi0;
layout(location = 9) flat out ivec4 oi1;
layout(location = 10) flat out uvec4 ou0;
layout(location = 11) flat out uvec4 ou1;
void main() {
  o0 = a0; o1 = a1; o2 = a2; o3 = a3; o4 = a4; o5 = a5; o6 = a6; o7 = a7;
  oi0 = i0; oi1 = i1; ou0 = u0; ou1 = u1;
  gl_Position = vec4(a0.x, a1.y, 0.5, 1.0);
}
