// The display pass (DESIGN.md section 6): moves one image between the fragment
// processors' memory (records/fragment_records.h: owner by the 2D quad interleave, slot
// per owned quad, component-major; the per-format words of records/
// fragment_state_records.h) and an image-shaped region of the machine's image buffer laid
// out as vkCmdCopyImageToBuffer writes the attachment (tightly packed rows,
// bytes_per_pixel per texel, one aspect). One invocation per 32-bit word of the image
// region, so that texels smaller than a word (R8, R8G8, D16, S8) are packed by one
// invocation without races. direction 0 displays (memory -> image), direction 1 loads
// (image -> memory; a clear is a load of a cleared image). One dispatch moves every image
// of the framebuffer: workgroup row y is region y of the region table
// (records/fragment_records.h), since every dispatch costs lavapipe a thread hand-off.
#version 450
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 64) in;  // kDisplayGroupWords

layout(std430, binding = 0) buffer Memory { uint words[]; } memory;
layout(std430, binding = 1) buffer Images { uint words[]; } images;

layout(push_constant) uniform Params {
  uint units;
  uint width;
  uint height;
  uint direction;
  uint slot_words;  // memory words per quad slot
  uint regions;     // entries of the region table
} params;

#include "records/fragment_records.h"

// Per region: (component: first word of the image's component in a slot; first word of
// the region in the image buffer; bytes per pixel: 1, 2, 4, 8 or 16; value mask: the bits
// of a texel that are loaded, 0x00ffffff for X8_D24), (image words: ceil(width * height *
// bytes per pixel / 4), 0, 0, 0).
layout(std140, binding = kDisplayRegionBinding) uniform Regions {
  uvec4 v[kDisplayMaxRegions * kDisplayRegionVec4s];
} regions;

// pom_fragment_component_word with its per-dispatch parts computed once per invocation
// (g_stride, g_slots, g_slots_per_row: the interleave stride's loop and two divisions,
// each a scalar loop over the lanes on llvmpipe), the same words.
uint g_stride, g_slots, g_slots_per_row;
uint g_component;
uint pixel_word(uint pixel, uint words_per_pixel) {
  uint y = pixel / params.width;
  uint x = pixel - y * params.width;
  uint qx = x / 2u, qy = y / 2u;
  uint owner = pom_fragment_owner_strided(qx, qy, g_stride, params.units);
  uint slot = pom_fragment_slot_of(owner, qx, qy, g_slots, g_slots_per_row, params.units);
  return pom_fragment_slot_component_word(slot, x, y, params.slot_words, g_component, words_per_pixel);
}

void main() {
  uint region = gl_WorkGroupID.y;
  if (region >= params.regions) return;
  uvec4 r = regions.v[kDisplayRegionVec4s * region];
  uint image_words = regions.v[kDisplayRegionVec4s * region + 1u].x;
  g_component = r.x;
  uint image_word = r.y, bpp = r.z, value_mask = r.w;
  uint w = gl_GlobalInvocationID.x;
  uint pixels = params.width * params.height;
  if (w >= image_words) return;
  g_stride = pom_fragment_interleave_stride(params.units);
  g_slots = pom_fragment_slots(params.width, params.height, params.units);
  g_slots_per_row = pom_fragment_slots_per_row(params.width, params.units);
  if (bpp >= 4u) {
    uint words_per_pixel = bpp / 4u;
    uint m = pixel_word(w / words_per_pixel, words_per_pixel) + w % words_per_pixel;
    if (params.direction == 0u) images.words[image_word + w] = memory.words[m] & value_mask;
    else memory.words[m] = images.words[image_word + w] & value_mask;
    return;
  }
  uint per_word = 4u / bpp;
  uint texel_mask = (1u << (8u * bpp)) - 1u;
  uint packed = params.direction == 0u ? 0u : images.words[image_word + w];
  for (uint i = 0u; i < per_word; ++i) {
    uint pixel = w * per_word + i;
    if (pixel >= pixels) break;
    uint m = pixel_word(pixel, 1u);
    uint shift = 8u * bpp * i;
    if (params.direction == 0u) packed |= (memory.words[m] & texel_mask & value_mask) << shift;
    else memory.words[m] = (packed >> shift) & texel_mask & value_mask;
  }
  if (params.direction == 0u) images.words[image_word + w] = packed;
}
