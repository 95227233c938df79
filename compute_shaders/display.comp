// The display pass of this slice (DESIGN.md section 6): one invocation per pixel moves
// the pixel between the fragment processors' memory (records/fragment_records.h: owner by
// the 2D quad interleave, slot per owned quad, component-major) and image-shaped buffers
// of width * height words, row-major: colour as packed R8G8B8A8_UNORM, depth as fp32 bits.
// direction 0 displays (memory -> images), direction 1 loads (images -> memory; a clear
// is a load of a cleared image). Writing the app's VkImages is a later step.
#version 450
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 64) in;

layout(std430, binding = 0) buffer Memory { uint words[]; } memory;
layout(std430, binding = 1) buffer ColorImage { uint words[]; } color_image;
layout(std430, binding = 2) buffer DepthImage { uint words[]; } depth_image;

layout(push_constant) uniform Params {
  uint units;
  uint width;
  uint height;
  uint direction;
} params;

#include "records/fragment_records.h"

void main() {
  uint index = gl_GlobalInvocationID.x;
  if (index >= params.width * params.height) return;
  uint x = index % params.width, y = index / params.width;
  uint c = pom_fragment_pixel_word(x, y, params.width, params.height, params.units, kFragmentWordColor);
  uint d = pom_fragment_pixel_word(x, y, params.width, params.height, params.units, kFragmentWordDepth);
  if (params.direction == 0u) {
    color_image.words[index] = memory.words[c];
    depth_image.words[index] = memory.words[d];
  } else {
    memory.words[c] = color_image.words[index];
    memory.words[d] = depth_image.words[index];
  }
}
