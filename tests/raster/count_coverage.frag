// Native reference for the rasterizer tests: every fragment adds 1/255 to an R8G8B8A8
// UNORM target through ONE + ONE blending (8-bit saturating integer adds in lavapipe), so
// each pixel ends up holding how many primitives covered it.
#version 450
layout(location = 0) out vec4 out_color;
void main() { out_color = vec4(1.0 / 255.0, 0.0, 0.0, 1.0 / 255.0); }
