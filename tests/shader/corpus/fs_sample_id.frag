#version 450
// Unsupported: per-sample shading (gl_SampleID).
layout(location = 0) out vec4 color;
void main() { color = vec4(float(gl_SampleID)); }
