#version 450
// Unsupported for now: implicit-LOD sampling of a cube map.
layout(set = 0, binding = 0) uniform samplerCube sky;
layout(location = 0) in vec3 v_dir;
layout(location = 0) out vec4 color;
void main() { color = texture(sky, v_dir); }
