#version 450
// Unsupported: textureQueryLod has no compute equivalent yet.
layout(set = 0, binding = 0) uniform sampler2D tex;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 color;
void main() { color = vec4(textureQueryLod(tex, v_uv), 0.0, 1.0); }
