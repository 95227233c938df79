#version 450
// textureQueryLod of a mipmapped cube map (bindings 8 and 9, fragment_compare.h: trilinear
// and nearest-mip samplers): llvmpipe answers with the LOD it samples with, per pixel from
// the face-projected fine derivatives of the direction. The directions are scaled so that
// the scene spans several levels and magnification.
layout(set = 0, binding = 8) uniform samplerCube sky;
layout(set = 0, binding = 9) uniform samplerCube sky_nearest_mip;
layout(location = 0) in vec3 v_dir;
layout(location = 0) out vec4 color;
layout(location = 1) out vec4 more;
void main() {
  color = vec4(textureQueryLod(sky, v_dir), textureQueryLod(sky_nearest_mip, v_dir.zxy));
  more = vec4(textureQueryLod(sky, v_dir * 0.05), textureQueryLod(sky_nearest_mip, v_dir * 7.0));
}
