// The display pass (DESIGN.md section 6): moves one image between the fragment
// processors' memory (records/fragment_records.h: owner by the 2D quad interleave, slot
// per owned quad, component-major; the per-format words of records/
// fragment_state_records.h) and an image-shaped region of the machine's image buffer laid
// out as vkCmdCopyImageToBuffer writes the attachment (tightly packed rows,
// bytes_per_pixel per texel, one aspect). One dispatch a region (an aspect of an
// attachment), in a pipeline specialized for its direction, its texel size and, on a
// load, whether the region is one cleared texel: llvmpipe runs both sides of every branch
// (an if only masks lanes, lp_bld_nir_soa.c), so a kernel that chose its path at run
// time paid for every path's storage accesses (the load of a 1280x720 pass took 16 ms
// instead of 4).
//
// Texels of 4 bytes and more: one invocation per quad column of kDisplayGroupRows quad
// rows (x: the quad column, workgroup y: the rows, so no division finds the quad; fewer
// workgroups, each a kernel call for lavapipe), whose block of the memory moves as whole
// uvec4s and its pixels as words, uvec2s or uvec4s of the image: on llvmpipe every storage
// access is a loop over the lanes, and an integer division a scalar one. Pixels outside
// an odd-sized image are not touched in the image; on a load their memory words get 0
// (nothing reads them: the fragment processors merge and the display moves covered
// pixels inside the image only). Smaller texels (R8, R8G8, D16, S8): one invocation per
// 32-bit word of the image region (a grid-stride loop over the dispatch), so that texels
// sharing a word are packed by one invocation without races.
#version 450
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 64) in;  // kDisplayGroupQuads

layout(std430, binding = 0) buffer Memory { uvec4 v[]; } memory;
#define MEM_WORD(w) memory.v[(w) >> 2][(w) & 3u]
layout(std430, binding = 1) buffer Images { uint words[]; } images;
layout(std430, binding = 3) buffer ImageVectors { uvec4 v[]; } image_vectors;  // binding 1's buffer

// The dispatch's path (records/fragment_records.h kDisplaySpec*).
layout(constant_id = 0) const uint kLoad = 0u;        // 0: memory -> image (display), 1: image -> memory
layout(constant_id = 1) const uint kTexelWords = 1u;  // words a texel: 1, 2 or 4; 0 for 1 and 2-byte texels
layout(constant_id = 2) const uint kFill = 0u;        // a load of one texel into every pixel

layout(push_constant) uniform Params {
  uint units;
  uint width;
  uint height;
  uint slot_words;        // memory words per quad slot
  uint region;            // the region table's entry this dispatch moves
  uint units_reciprocal;  // float bits of 1 / units (records/small_division.h)
  uint slots;             // pom_fragment_slots and pom_fragment_slots_per_row of the framebuffer
  uint slots_per_row;
} params;

#include "records/fragment_records.h"
#include "records/small_division.h"

// Per region: (component: first word of the image's component in a slot; first word of
// the region in the image buffer, a multiple of 4; bytes per pixel: 1, 2, 4, 8 or 16;
// value mask: the bits of a texel that are loaded, 0x00ffffff for X8_D24), (image words:
// ceil(width * height * bytes per pixel / 4), 0, 0, 0). A region to fill holds its one
// texel at its first word.
layout(std140, binding = kDisplayRegionBinding) uniform Regions {
  uvec4 v[kDisplayMaxRegions * kDisplayRegionVec4s];
} regions;

// pom_fragment_slot_of of a quad, the divisions by n as multiplies (records/small_division.h).
uint g_stride;  // the interleave stride, once per invocation
uint quad_slot(uint qx, uint qy) {
  float reciprocal = uintBitsToFloat(params.units_reciprocal);
  uint owner = pom_owner_by(qx, qy, g_stride, params.units, reciprocal);
  return pom_slot_by(owner, qx, qy, params.slots, params.slots_per_row, reciprocal);
}

// With kFill: the region's one texel, which every pixel gets.
uvec4 g_fill_texel = uvec4(0u);

// One quad of a region of 4, 8 or 16-byte texels.
void move_quad(uint qx, uint qy, uint component, uint image_word, uint value_mask) {
  const uint words_per_pixel = kTexelWords;
  uint x0 = 2u * qx, y0 = 2u * qy;
  uint block = (quad_slot(qx, qy) * params.slot_words + component) >> 2;  // uvec4s: 4 * words_per_pixel words
  const bool load = kLoad != 0u;
  if (kFill != 0u) {
    // Every pixel's words, inside the image or not (nothing reads the others).
    uvec4 t = g_fill_texel;
    if (words_per_pixel == 1u) {
      memory.v[block] = uvec4(t.x & value_mask);
    } else if (words_per_pixel == 2u) {
      memory.v[block] = t.xyxy;
      memory.v[block + 1u] = t.xyxy;
    } else {
      for (uint p = 0u; p < 4u; ++p) memory.v[block + p] = t;
    }
    return;
  }
  if (words_per_pixel == 1u) {
    uvec4 v = load ? uvec4(0u) : memory.v[block];
    for (uint p = 0u; p < 4u; ++p) {
      uint x = x0 + (p & 1u), y = y0 + (p >> 1);
      if (x >= params.width || y >= params.height) continue;
      uint at = image_word + y * params.width + x;
      if (load) v[p] = images.words[at] & value_mask;
      else images.words[at] = v[p] & value_mask;
    }
    if (load) memory.v[block] = v;
    return;
  }
  if (words_per_pixel == 2u) {
    // Pixel p's two words: component 2 (p & 1) of uvec4 p >> 1 of the block; in the image,
    // words 2 (y * width + x) of the region (8-byte texels start at even words).
    uvec4 top = load ? uvec4(0u) : memory.v[block];
    uvec4 bottom = load ? uvec4(0u) : memory.v[block + 1u];
    for (uint p = 0u; p < 4u; ++p) {
      uint x = x0 + (p & 1u), y = y0 + (p >> 1);
      if (x >= params.width || y >= params.height) continue;
      uint at = image_word + 2u * (y * params.width + x);
      uint k = 2u * (p & 1u);
      if (load) {
        uvec2 texel = uvec2(images.words[at], images.words[at + 1u]);
        if (p < 2u) {
          top[k] = texel.x;
          top[k + 1u] = texel.y;
        } else {
          bottom[k] = texel.x;
          bottom[k + 1u] = texel.y;
        }
      } else {
        uvec4 half_block = p < 2u ? top : bottom;
        images.words[at] = half_block[k];
        images.words[at + 1u] = half_block[k + 1u];
      }
    }
    if (load) {
      memory.v[block] = top;
      memory.v[block + 1u] = bottom;
    }
    return;
  }
  // 16-byte texels: pixel p is uvec4 p of the block, and one uvec4 of the image.
  for (uint p = 0u; p < 4u; ++p) {
    uint x = x0 + (p & 1u), y = y0 + (p >> 1);
    if (x >= params.width || y >= params.height) continue;
    uint at = (image_word >> 2) + y * params.width + x;
    if (load) memory.v[block + p] = image_vectors.v[at];
    else image_vectors.v[at] = memory.v[block + p];
  }
  if (load) {
    // The block's pixels outside the image get 0, as with the smaller texels.
    for (uint p = 0u; p < 4u; ++p)
      if (x0 + (p & 1u) >= params.width || y0 + (p >> 1) >= params.height) memory.v[block + p] = uvec4(0u);
  }
}

// One word of a region of 1 or 2-byte texels.
void move_word(uint w, uint component, uint image_word, uint bpp, uint value_mask) {
  uint pixels = params.width * params.height;
  uint per_word = 4u / bpp;
  uint texel_mask = (1u << (8u * bpp)) - 1u;
  uint packed = kLoad == 0u || kFill != 0u ? 0u : images.words[image_word + w];
  if (kFill != 0u) {
    // The one texel, in every texel of the word.
    uint texel = g_fill_texel.x & texel_mask;
    packed = 0u;
    for (uint i = 0u; i < per_word; ++i) packed |= texel << (8u * bpp * i);
  }
  for (uint i = 0u; i < per_word; ++i) {
    uint pixel = w * per_word + i;
    if (pixel >= pixels) break;
    uint y = pixel / params.width;
    uint x = pixel - y * params.width;
    uint m = pom_fragment_slot_component_word(quad_slot(x / 2u, y / 2u), x, y, params.slot_words, component, 1u);
    uint shift = 8u * bpp * i;
    if (kLoad == 0u) packed |= (MEM_WORD(m) & texel_mask & value_mask) << shift;
    else MEM_WORD(m) = (packed >> shift) & texel_mask & value_mask;
  }
  if (kLoad == 0u) images.words[image_word + w] = packed;
}

void main() {
  uvec4 r = regions.v[kDisplayRegionVec4s * params.region];
  uvec4 r1 = regions.v[kDisplayRegionVec4s * params.region + 1u];
  uint image_words = r1.x;
  uint component = r.x, image_word = r.y, bpp = r.z, value_mask = r.w;
  if (kFill != 0u) {
    // One load of the texel's words for the invocation (a region starts at a multiple of
    // 4 words; a texel has at most 4).
    g_fill_texel = image_vectors.v[image_word >> 2];
  }
  g_stride = pom_fragment_interleave_stride(params.units);
  uint qx = gl_GlobalInvocationID.x, qy = gl_WorkGroupID.y;
  if (kTexelWords != 0u) {
    // kDisplayGroupRows quad rows a workgroup: a workgroup costs lavapipe a call of the
    // kernel and its setup.
    uint rows = (params.height + 1u) / 2u;
    if (qx < pom_quads_per_row(params.width))
      for (uint k = 0u; k < kDisplayGroupRows; ++k) {
        uint row = qy * kDisplayGroupRows + k;
        if (row < rows) move_quad(qx, row, component, image_word, value_mask);
      }
  } else {
    // The invocations of the dispatch, in order, stride over the region's words.
    uint invocations = gl_NumWorkGroups.x * gl_WorkGroupSize.x * gl_NumWorkGroups.y;
    uint first = qy * gl_NumWorkGroups.x * gl_WorkGroupSize.x + qx;
    for (uint w = first; w < image_words; w += invocations) move_word(w, component, image_word, bpp, value_mask);
  }
}
