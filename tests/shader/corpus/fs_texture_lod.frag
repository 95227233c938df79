#version 450
// One implicit-LOD sample of the mipmapped texture, minified across many levels.
layout(set = 0, binding = 0) uniform sampler2D tex;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() { color = texture(tex, v_uv); }
