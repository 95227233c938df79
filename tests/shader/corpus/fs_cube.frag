#version 450
// Implicit-LOD sampling of a mipmapped cube map (fragment_compare.h, bindings 8 and 9):
// llvmpipe selects the face and computes the LOD per pixel from face-projected fine
// derivatives; the translation samples with the fine derivatives of the direction. A
// trilinear and a nearest-mip sampler (llvmpipe's shortcut level rounding).
layout(set = 0, binding = 8) uniform samplerCube sky;
layout(set = 0, binding = 9) uniform samplerCube sky_nearest_mip;
layout(location = 0) in vec3 v_dir;
layout(location = 0) out vec4 color;
layout(location = 1) out vec4 nearest_mip;
void main() {
  color = texture(sky, v_dir);
  nearest_mip = texture(sky_nearest_mip, v_dir.zxy);
}
