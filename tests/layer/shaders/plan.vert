// Vertex shader of the render-pass plan tests: a position attribute, a dynamic uniform
// buffer offset and a push-constant colour, so every kind of bound state is used.
#version 450
layout(location = 0) in vec2 position;
layout(set = 0, binding = 0) uniform Offset { vec4 offset; } u;
layout(push_constant) uniform Push { vec4 color; } pc;
layout(location = 0) out vec4 color;
void main() {
  gl_Position = vec4(position, 0.0, 1.0) + u.offset;
  color = pc.color;
}
