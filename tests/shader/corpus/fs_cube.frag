#version 450
// Implicit-LOD sampling of a mipmapped cube map (fragment_compare.h, bindings 8 and 9):
// llvmpipe selects the face per pixel and computes the LOD from face-projected
// derivatives, per quad without a bias and per pixel with one; the nearest-mip sampler
// takes llvmpipe's shortcut level rounding. Without the samplers' state the unbiased
// samples are refused (Unsupported.ImplicitLodOnCubeMapsWithoutSamplerState).
layout(set = 0, binding = 8) uniform samplerCube sky;
layout(set = 0, binding = 9) uniform samplerCube sky_nearest_mip;
layout(location = 0) in vec3 v_dir;
layout(location = 1) in vec4 v_b;
layout(location = 0) out vec4 color;
layout(location = 1) out vec4 biased;
layout(location = 2) out vec4 nearest_mip;
void main() {
  color = texture(sky, v_dir);
  biased = texture(sky, v_dir, v_b.w * 1.5);
  nearest_mip = texture(sky_nearest_mip, v_dir.zxy);
}
