// Fragment shader of the render-pass plan tests, with a specialization constant the
// tests give a value to (the pipeline copy must keep it).
#version 450
layout(constant_id = 7) const float kScale = 1.0;
layout(location = 0) in vec4 color;
layout(location = 0) out vec4 result;
void main() { result = color * kScale; }
