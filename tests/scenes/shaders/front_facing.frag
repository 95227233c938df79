// Scenes (culling and winding): the vertex colour on front faces, its complement on back faces.
#version 450
layout(location = 0) in vec4 v_color;
layout(location = 0) out vec4 out_color;
void main() { out_color = gl_FrontFacing ? v_color : vec4(1.0 - v_color.rgb, v_color.a); }
