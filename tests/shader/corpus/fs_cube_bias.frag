#version 450
// Implicit-LOD sampling of a mipmapped cube map with a shader bias (fragment_compare.h,
// binding 8): the translation samples with explicit Lod = llvmpipe's per-pixel cube LOD
// plus the bias (fragment_lod.h).
layout(set = 0, binding = 8) uniform samplerCube sky;
layout(location = 0) in vec3 v_dir;
layout(location = 1) in vec4 v_b;
layout(location = 0) out vec4 color;
void main() { color = texture(sky, v_dir, v_b.w * 1.5); }
