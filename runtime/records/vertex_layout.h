// The post-transform vertex layout: what vertex shading (the app's vertex shader
// translated to a compute shader) writes for every vertex, and what the CPU geometry
// stage reads. Valid both as C++17 and as GLSL 4.50 so the generated vertex wrapper can
// include it.
//
// One vertex is `stride` consecutive 32-bit words (little endian floats):
//
//   word 0..3   clip-space position x, y, z, w          (gl_Position)
//   word 4      point size                              (gl_PointSize; 1.0 when unwritten)
//   word 5..    clip distances, `clip_count` words       (gl_ClipDistance[0..])
//   then        cull distances, `cull_count` words       (gl_CullDistance[0..])
//               clip_count + cull_count <= 8 (lavapipe's maxCombinedClipAndCullDistances)
//   then        gl_ViewportIndex (int bits), one word, only when `viewport_index` is 1
//   then        padding up to a multiple of 4 words
//   varyings    `varying_count` slots of 4 words each (vec4 per Location, unwritten
//               components are don't-care), at pom_vertex_varyings_offset()
//
// stride = varyings offset + 4 * varying_count, always a multiple of 4 words (16 bytes),
// so a vertex can also be addressed as an array of vec4. Vertex i of a draw starts at word
// i * stride of the post-transform buffer.
//
// Interpolation is per varying slot (per Location): smooth (perspective-correct), flat
// (taken from the provoking vertex, the first one) or noperspective (linear in screen
// space). Flat integer varyings are stored as their bit patterns and only ever copied.
#ifndef POM_VERTEX_LAYOUT_H
#define POM_VERTEX_LAYOUT_H

#include "dual_language.h"

#ifdef __cplusplus
namespace pom::records {
#endif

POM_CONST uint kVertexWordPosition = 0u;
POM_CONST uint kVertexWordPointSize = 4u;
POM_CONST uint kVertexWordDistances = 5u;
POM_CONST uint kMaxClipCullDistances = 8u;
POM_CONST uint kMaxVaryingSlots = 32u;  // maxVertexOutputComponents 128 / 4

POM_CONST uint kInterpSmooth = 0u;
POM_CONST uint kInterpFlat = 1u;
POM_CONST uint kInterpNoPerspective = 2u;

POM_FN uint pom_vertex_varyings_offset(uint clip_count, uint cull_count) {
  return (kVertexWordDistances + clip_count + cull_count + 3u) & ~3u;
}
POM_FN uint pom_vertex_stride(uint clip_count, uint cull_count, uint varying_count) {
  return pom_vertex_varyings_offset(clip_count, cull_count) + 4u * varying_count;
}

#ifdef __cplusplus
static_assert(pom_vertex_varyings_offset(0, 0) == 8, "");
static_assert(pom_vertex_varyings_offset(3, 0) == 8, "");
static_assert(pom_vertex_varyings_offset(4, 4) == 16, "");
static_assert(pom_vertex_stride(0, 0, 2) == 16, "");

// The layout of one pipeline's post-transform vertices, as the CPU uses it.
struct VertexLayout {
  uint clip_count = 0;
  uint cull_count = 0;
  uint viewport_index = 0;  // 1: the vertex shader writes gl_ViewportIndex
  uint varying_count = 0;
  uint interpolation[kMaxVaryingSlots] = {};  // kInterp* per slot

  constexpr uint cull_offset() const { return kVertexWordDistances + clip_count; }
  constexpr uint viewport_index_word() const { return kVertexWordDistances + clip_count + cull_count; }
  // The viewport-index word takes the place of one more distance word.
  constexpr uint varyings_offset() const {
    return pom_vertex_varyings_offset(clip_count, cull_count + viewport_index);
  }
  constexpr uint stride() const { return pom_vertex_stride(clip_count, cull_count + viewport_index, varying_count); }
  // True when the counts are within the limits above and every slot has a known mode.
  constexpr bool valid() const {
    if (clip_count + cull_count > kMaxClipCullDistances || varying_count > kMaxVaryingSlots || viewport_index > 1u)
      return false;
    for (uint i = 0; i < varying_count; ++i)
      if (interpolation[i] > kInterpNoPerspective) return false;
    return true;
  }
};

}  // namespace pom::records
#endif

#endif  // POM_VERTEX_LAYOUT_H
