#version 450
// gl_FragCoord (with its interpolated z and 1/w), gl_FrontFacing, gl_PrimitiveID;
// float and signed-integer outputs.
layout(location = 0) out vec4 coord;
layout(location = 1) out ivec4 ids;
void main() {
  coord = gl_FragCoord;
  ids = ivec4(gl_FrontFacing ? 1 : -1, gl_PrimitiveID, int(gl_FragCoord.x) - 40, 3);
}
