// Native reference for the rasterizer tests: positions arrive in clip space and pass
// through unchanged, so lavapipe rasterizes exactly what the CPU geometry stage was given.
#version 450
layout(location = 0) in vec4 in_position;
void main() { gl_Position = in_position; }
