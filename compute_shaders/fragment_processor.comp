// The fragment processor kernel (issue 5 items 5-6, first slice; DESIGN.md sections 3 and
// 6; paper 4.1). Invocation f is fragment processor f. It listens to one rasterizer's
// ring at a time, (r, f) of the network written by the routers (texture stage), starting
// with the pass's first rasterizer, and switches to rasterizer `next` when it consumes a
// NextR, which makes it follow the distribution processor's linked list of blocks: the
// quads it merges arrive in API order per pixel. A barrier met in the followed ring is
// completed by consuming its copy (same barrier_sequence) from every other ring, with only
// state records allowed before it; then the kernel resumes with rasterizer `resume`. It
// returns when the ring it needs is empty and resumes in the next round from the cursor
// it keeps in device memory (records/fragment_records.h). No spinning.
//
// Per covered pixel of a shaded quad, in order: depth test (every VkCompareOp, D32_SFLOAT
// compares fp32) with optional write, then the colour write to an R8G8B8A8_UNORM target
// with optional blending, in lavapipe's arithmetic (LAVAPIPE-EXACTNESS.md "Colour output
// and blending"): float to UNORM8 is clamp (NaN to 0) then round-to-nearest-even of x*255;
// SRC_ALPHA / ONE_MINUS_SRC_ALPHA with ADD (colour and alpha alike) multiplies each term
// in 8-bit normalized arithmetic and adds with saturation (see merge_pixel).
// Framebuffer memory: unit f's slots, component-major per owned quad.
#version 450
#extension GL_GOOGLE_include_directive : require

layout(local_size_x = 16) in;

layout(std430, binding = 0) buffer InRings { uint words[]; } in_rings;  // (r, f) rings
layout(std430, binding = 1) buffer Memory { uint words[]; } memory;     // all units' framebuffer memory
layout(std430, binding = 2) buffer Cursors { uint words[]; } cursors;   // kFragmentCursorWords each

layout(push_constant) uniform Params {
  uint units;
  uint ring_words;
  uint width;
  uint height;
  uint depth_flags;  // kDepthFlag*, compare op << kDepthCompareShift
  uint blend;        // kBlend*
} params;

#define POM_RING_WORDS in_rings.words
#include "ring_access.glsl"
#include "records/ring_records.h"
#include "records/quad_records.h"
#include "records/fragment_records.h"

uint in_ring(uint r, uint f) { return (r * params.units + f) * params.ring_words; }

bool depth_passes(float z, float stored) {
  switch ((params.depth_flags >> kDepthCompareShift) & 7u) {
    case 0u: return false;             // NEVER
    case 1u: return z < stored;        // LESS
    case 2u: return z == stored;       // EQUAL
    case 3u: return z <= stored;       // LESS_OR_EQUAL
    case 4u: return z > stored;        // GREATER
    case 5u: return z != stored;       // NOT_EQUAL
    case 6u: return z >= stored;       // GREATER_OR_EQUAL
    default: return true;              // ALWAYS
  }
}

int to_unorm8(float v) {
  precise float scaled = v * 255.0;
  if (!(v > 0.0)) return 0;  // negative and NaN
  if (v >= 1.0) return 255;
  return int(roundEven(scaled));
}

// x * y / 255 rounded, llvmpipe's 8-bit normalized multiply (lp_build_mul_norm).
ivec4 mul_unorm8(ivec4 x, ivec4 y) {
  ivec4 t = x * y;
  return (t + (t >> 8) + 0x80) >> 8;
}

// One covered pixel: memory word offsets of its colour and depth.
// Returns whether it passed the depth test.
bool merge_pixel(uint color_word, uint depth_word, float z, vec4 src) {
  if ((params.depth_flags & kDepthFlagTest) != 0u) {
    float stored = uintBitsToFloat(memory.words[depth_word]);
    if (!depth_passes(z, stored)) return false;
    if ((params.depth_flags & kDepthFlagWrite) != 0u) memory.words[depth_word] = floatBitsToUint(z);
  }
  ivec4 s = ivec4(to_unorm8(src.r), to_unorm8(src.g), to_unorm8(src.b), to_unorm8(src.a));
  ivec4 result = s;
  if (params.blend == kBlendSrcAlphaOver) {
    uint packed = memory.words[color_word];
    ivec4 d = ivec4(int(packed & 0xffu), int((packed >> 8) & 0xffu), int((packed >> 16) & 0xffu), int(packed >> 24));
    // Measured on this lavapipe (every channel of 4096 pixels over a depth-attached
    // target): factor multiplies round(x*y/255) as `t = x*y; (t + (t >> 8) + 0x80) >> 8`,
    // then a saturating add. The lerp form dst + ((a' * (src - dst) + 128) >> 8) of
    // LAVAPIPE-EXACTNESS.md differs in about a quarter of the channels here.
    ivec4 a = ivec4(s.a);
    result = min(mul_unorm8(s, a) + mul_unorm8(d, 255 - a), ivec4(255));
  }
  memory.words[color_word] = uint(result.r) | (uint(result.g) << 8) | (uint(result.b) << 16) | (uint(result.a) << 24);
  return true;
}

void merge_quad(uint f, uint cursor, uint e) {
  uint header = in_rings.words[e];
  uint coverage = pom_quad_coverage(header);
  uint position = in_rings.words[e + kShadedWordPosition];
  uint qx = pom_unpack_x(position) / 2u, qy = pom_unpack_y(position) / 2u;
  if (pom_fragment_owner(qx, qy, params.units) != f || 2u * qy >= params.height || 2u * qx >= params.width) {
    cursors.words[cursor + kFragWordOrderErrors] += 1u;  // routed to the wrong unit
    return;
  }
  uint base = (f * pom_fragment_slots(params.width, params.height, params.units) +
               pom_fragment_slot(qx, qy, params.width, params.units)) * kFragmentQuadWords;
  uint passed = 0u;
  for (uint p = 0u; p < 4u; ++p) {
    if ((coverage & (1u << p)) == 0u) continue;
    float z = uintBitsToFloat(in_rings.words[e + kShadedWordDepth + p]);
    vec4 c;
    for (uint k = 0u; k < 4u; ++k) c[k] = uintBitsToFloat(in_rings.words[e + kShadedWordColor + 4u * p + k]);
    if (merge_pixel(base + kFragmentWordColor + p, base + kFragmentWordDepth + p, z, c)) passed += 1u;
  }
  cursors.words[cursor + kFragWordQuads] += 1u;
  cursors.words[cursor + kFragWordFragments] += bitCount(coverage);
  cursors.words[cursor + kFragWordPassed] += passed;
}

// Collects the copies of the pending barrier from the rings that have not delivered
// theirs; true when it is complete (and the kernel may go on), false to stop this round.
bool collect_barrier(uint f, uint cursor) {
  uvec2 mask = uvec2(cursors.words[cursor + kFragWordBarrierLo], cursors.words[cursor + kFragWordBarrierHi]);
  uint sequence = cursors.words[cursor + kFragWordBarrierSeq];
  bool complete = true;
  for (uint r = 0u; r < params.units; ++r) {
    uint bit = 1u << (r & 31u);
    if (((r < 32u ? mask.x : mask.y) & bit) != 0u) continue;
    uint ring = in_ring(r, f);
    bool found = false;
    while (!found && pom_ring_used(ring) > 0u) {
      uint e = pom_ring_read_entry(ring);
      uint header = in_rings.words[e];
      uint type = pom_header_type(header);
      if (type == kRecordState) {
        cursors.words[cursor + kFragWordStates] += 1u;
      } else if ((type == kRecordBarrierR || type == kRecordBarrierF) && in_rings.words[e + 1u] == sequence) {
        found = true;
      } else {
        // Only state may precede a barrier's copy in the streams not being followed.
        cursors.words[cursor + kFragWordOrderErrors] += 1u;
      }
      pom_ring_commit_read(ring);
    }
    if (found) {
      if (r < 32u) mask.x |= bit; else mask.y |= bit;
    } else {
      complete = false;
    }
  }
  cursors.words[cursor + kFragWordBarrierLo] = mask.x;
  cursors.words[cursor + kFragWordBarrierHi] = mask.y;
  if (!complete) return false;
  uint action = cursors.words[cursor + kFragWordBarrier] - 1u;
  cursors.words[cursor + kFragWordBarrier] = 0u;
  cursors.words[cursor + kFragWordBarriers] += 1u;
  // Actions take effect once every copy is in; end of pass is the only one of this slice.
  if (action == kBarrierActionEndOfPass) cursors.words[cursor + kFragWordEndOfPass] += 1u;
  uint resume = cursors.words[cursor + kFragWordBarrierResume];
  if (resume < params.units) cursors.words[cursor + kFragWordListen] = resume;
  else cursors.words[cursor + kFragWordOrderErrors] += 1u;
  return true;
}

void main() {
  uint f = gl_GlobalInvocationID.x;
  if (f >= params.units) return;
  uint cursor = f * kFragmentCursorWords;
  for (;;) {
    if (cursors.words[cursor + kFragWordBarrier] != 0u) {
      if (!collect_barrier(f, cursor)) return;
      continue;
    }
    uint ring = in_ring(cursors.words[cursor + kFragWordListen], f);
    if (pom_ring_used(ring) == 0u) {
      cursors.words[cursor + kFragWordStalls] += 1u;
      return;
    }
    uint e = pom_ring_read_entry(ring);
    uint header = in_rings.words[e];
    uint type = pom_header_type(header);
    if (type == kRecordShadedQuad) {
      merge_quad(f, cursor, e);
    } else if (type == kRecordNextR) {
      uint next = in_rings.words[e + 1u];
      if (next < params.units) {
        cursors.words[cursor + kFragWordListen] = next;
        cursors.words[cursor + kFragWordNextR] += 1u;
      } else {
        cursors.words[cursor + kFragWordOrderErrors] += 1u;
      }
    } else if (type == kRecordBarrierR || type == kRecordBarrierF) {
      uint r = cursors.words[cursor + kFragWordListen];
      cursors.words[cursor + kFragWordBarrier] = 1u + in_rings.words[e + 3u];  // 1 + action
      cursors.words[cursor + kFragWordBarrierLo] = r < 32u ? 1u << r : 0u;
      cursors.words[cursor + kFragWordBarrierHi] = r < 32u ? 0u : 1u << (r - 32u);
      cursors.words[cursor + kFragWordBarrierSeq] = in_rings.words[e + 1u];
      cursors.words[cursor + kFragWordBarrierResume] = in_rings.words[e + 2u];
    } else if (type == kRecordState) {
      cursors.words[cursor + kFragWordStates] += 1u;
    } else {
      cursors.words[cursor + kFragWordDropped] += 1u;
    }
    pom_ring_commit_read(ring);
  }
}
