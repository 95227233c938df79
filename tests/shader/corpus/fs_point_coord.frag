#version 450
// gl_PointCoord on points drawn natively (point list, gl_PointSize) and translated on the
// CPU reference's point quads and sprite planes (FragmentImage.PointCoord).
layout(location = 0) in vec4 v_a;
layout(location = 1) flat in ivec2 v_i;
layout(location = 0) out vec4 color;
void main() { color = vec4(gl_PointCoord, v_a.x + float(v_i.x), gl_FragCoord.z + gl_FragCoord.w); }
