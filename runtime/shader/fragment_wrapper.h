// The fragment compute wrapper: GLSL generated per interface signature that runs the
// app's translated fragment shader on 2x2 quads (one invocation per pixel, 4 consecutive
// invocations per quad: TL, TR, BL, BR), interpolating its inputs from per-primitive
// plane equations as llvmpipe does, and writing each quad's shaded-quad record
// (records/fragment_records.h) into the fragment-ring entry the texture gather took for it.
//
// Resources (descriptor set `layer_set`, after the app's sets):
//   binding 0  PomFragmentParams { uint quad_count; uint pipelines; uint attachments;
//              uint second_source; uint texel_requests[]; } (std430,
//              records/texture_records.h kParams*): the quads the buffers hold, n, the
//              colour blocks of a shaded record (the framebuffer's attachments, and the
//              second source when the run blends with it), and n counters the shader raises
//              with the texel-block requests its samples make, by owning pipeline
//              (texel_requests.h)
//   binding 1  quads: uvec4 per quad {x | y << 16 of the top-left pixel (even), primitive
//              index, coverage mask (bit i = lane i covered) | kQuadFlagFrontFacing,
//              1 + the word offset of the quad's fragment-ring entry (0: none: the quad is
//              shaded for its pair partner's sake only)}; the shader sets the last word to 0
//              once it has written the record (records/texture_records.h). In llvmpipe's SIMD pairs: quads
//              2k and 2k + 1 (one 8-lane subgroup) are the left and right quad of one 4x2
//              half of a 4-aligned 4x4 block of one primitive, both present (mask 0 for
//              one without coverage) whenever the half has any coverage. llvmpipe shades
//              such a half as one 8-wide vector, and some results depend on the whole
//              vector (lavapipe's seamless cube filter: its corner branch is taken for all
//              lanes when one lane needs it), so the compute subgroups must hold the same
//              pixels. The quad count is therefore even.
//   binding 2  primitives: kFragmentPrimitiveHeaderWords + 16 * input_slots words each:
//              [0] flags (bit 0: front facing) [1] primitive id [2..3] reserved
//              [4..6] z plane (a0, dadx, dady)  [8..10] 1/w plane
//              then per input location s and component c, at header + 16 s + 4 c:
//              (a0, dadx, dady) of that component; flat ones hold the provoking vertex's
//              bits in a0. Smooth planes are of a/w (llvmpipe pre-multiplies by 1/w).
//              a0 is the value at pixel (0,0)'s centre; a pixel (x, y) reads
//              fma(dady, y, fma(dadx, x, a0)), fused, x first; smooth values times 1/(1/w).
//              Shaders reading gl_PointCoord (layout.point_coord) have 8 more words
//              after the varyings, at kFragmentPrimitiveHeaderWords + 16 * input_slots:
//              { s.a0, s.dadx, s.dady, t.a0, t.dadx, t.dady, 0, 0 }, llvmpipe's sprite
//              planes (texcoord_coef, upper-left origin) *not* pre-multiplied by 1/w: for
//              a point of snapped width W (1/256 units, at least 256) centred at window
//              (px, py): s.dadx = t.dady = 256.0f / float(W), s.dady = t.dadx = 0,
//              s.a0 = 0.5 - s.dadx * (px - 0.5) (and t likewise with py), as the packets'
//              kPointCoordWords (runtime/records/ring_records.h); zeros for non-points.
//              The wrapper pre-multiplies them by the 1/w plane's a0 (point planes are
//              constant) and interpolates them perspective-correct, as llvmpipe does.
//   binding 3  the fragment rings (uvec4s): a quad's shaded record at its entry, colour
//              block c from location c (bits of the shader's type; zeros for attachments
//              past the shader's locations), the second source after them, the depth, and
//              coverage = covered AND not discarded AND bit 0 of gl_SampleMask when written
//              (one sample), 0 when every pixel was lost. The pixel's words are assembled
//              as FragmentOutputLayout says (colours, second source, depth, sample mask,
//              status).
//   binding 4 + k  (only for shaders reading input attachment index k, bit k of
//              FragmentOutputLayout::input_attachments) a VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE
//              view (2D, one level, one layer) of the image the subpass reads as input
//              attachment k; subpassLoad(a, offset) becomes texelFetch(view, pixel +
//              offset, 0) (fragment_input_attachments.h). The view's image needs
//              VK_IMAGE_USAGE_SAMPLED_BIT (the layer adds it) and must hold what the earlier
//              subpasses wrote before the dispatch.
// Dispatch ceil(quad_count * 4 / 64) workgroups of 64 invocations.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shader/shader_interface.h"

namespace pom::shader {

inline constexpr uint32_t kFragmentWrapperLocalSize = 64;
inline constexpr uint32_t kFragmentPrimitiveHeaderWords = 16;
inline constexpr uint32_t kFragmentInputAttachmentBinding = 4;  // + input attachment index

enum class QuadOperations : uint8_t {
  subgroup,       // GL_KHR_shader_subgroup_quad (lavapipe 22.3 supports it in compute)
  shared_memory,  // shared memory and subgroup barriers, for devices without quad ops
};

// Static state of a sampler the shader queries the LOD with (textureQueryLod): llvmpipe's
// answer depends on it, and a shader cannot read it. Keyed by the descriptor (set,
// binding) of the sampler or combined image sampler the query uses; the values are the
// app's VkSamplerCreateInfo ones. The layer passes it for immutable samplers, or
// translates per bound sampler state at draw time; a query without it is unsupported.
struct SamplerState {
  uint32_t set = 0, binding = 0;
  bool mip_nearest = false;  // VK_SAMPLER_MIPMAP_MODE_NEAREST (else LINEAR)
  float mip_lod_bias = 0.0f, min_lod = 0.0f, max_lod = 1000.0f;
};

// Which of the device's samplers filter anisotropically: the layer knows the device's
// samplers, not which one a draw binds (descriptor contents are not tracked).
enum class AnisotropicSamplers : uint8_t {
  none,  // no sampler does: every sample is translated for isotropic filtering
  some,  // a sample may go either way: translated so that both give llvmpipe's values
         // where that exists, else unsupported (a biased 2D sample)
  all,   // every sampler does
};

struct FragmentWrapperOptions {
  uint32_t layer_set = 0;
  QuadOperations quad_operations = QuadOperations::subgroup;
  // Count texel-block requests for the statistics (texel_requests.h); off, the shader
  // has no trace of it (the statistics cost nothing when they are disabled).
  bool count_texel_requests = false;
  // Whether a sampler the shader uses may filter anisotropically. llvmpipe's EWA path
  // then needs every 2D sample with a LOD from the quad run twice (fragment_rewriter.cpp),
  // which gives the same values without anisotropy, and a biased one another LOD, which
  // does not (so with `some` it is unsupported).
  AnisotropicSamplers anisotropic_samplers = AnisotropicSamplers::none;
  std::vector<SamplerState> samplers;
};

struct FragmentOutputLayout {
  uint32_t color_locations = 0;       // outputs at locations [0, color_locations)
  // Bit l: the shader declares an output at location l. An attachment without one gets
  // undefined values where its write mask lets them through (lavapipe writes values the
  // machine cannot know, measured: scene partial_color_outputs' history), so the layer
  // renders such a pipeline only with write mask 0 there; the wrapper's words for it are 0.
  uint32_t color_declared = 0;
  // Dual-source blending: the Location 0 Index 1 output, 4 words at src1_word (after the
  // colours, before the depth word).
  bool dual_source = false;
  uint32_t src1_word = 0;
  ScalarKind color_kind[8] = {};      // per location
  uint32_t input_slots = 0;           // varying slots the primitive records carry
  Interpolation interpolation[32] = {};  // per input slot (for the vertex layout)
  uint32_t pixel_words = 4;
  uint32_t depth_word = 0, sample_mask_word = 0, status_word = 0;
  bool writes_depth = false, writes_sample_mask = false;
  bool point_coord = false;  // the records carry the sprite planes (8 words, see above)
  bool reads_front_facing = false;  // gl_FrontFacing (llvmpipe's uses_frontface)
  uint32_t input_attachments = 0;  // bit k: binding 4 + k holds input attachment k
  // The shader samples or queries a cube map (llvmpipe's seamless cube filter decides per
  // 8-wide SIMD vector: the two side-by-side quads of a 4x2 half of a 4-aligned 4x4
  // block), or samples a 2D image with an explicit LOD through a possibly anisotropic
  // sampler (the EWA filter takes level sizes from the vector's lanes 0 and 1): the
  // machine must shade such quad pairs in one 8-lane group.
  bool simd_quad_pairs = false;
  uint32_t point_coord_word() const { return kFragmentPrimitiveHeaderWords + 16 * input_slots; }
  uint32_t primitive_words() const { return point_coord_word() + (point_coord ? 8u : 0u); }
};
// Every field equal: draws of shaders with equal layouts can share a machine run.
bool operator==(const FragmentOutputLayout& a, const FragmentOutputLayout& b);
inline bool operator!=(const FragmentOutputLayout& a, const FragmentOutputLayout& b) { return !(a == b); }

// Helper functions the rewritten fragment module imports from the wrapper.
struct FragmentHelperUse {
  std::vector<std::string> functions;  // link names, e.g. "pom_dpdx_v2"
  uint32_t input_attachments = 0;      // bit k: input attachment index k is read
  bool cube_maps = false;              // a cube map is sampled or queried
  // An explicit-LOD 2D sample through a possibly anisotropic sampler (the EWA path's level
  // sizes come from lanes 0 and 1 of the 8-lane vector).
  bool simd_quad_pairs = false;
  bool discards = false;  // OpKill, OpTerminateInvocation or OpDemoteToHelperInvocation
};

struct FragmentWrapper {
  std::string glsl;
  std::vector<std::string> imported_variables;
  std::vector<std::string> exported_functions;
  FragmentOutputLayout layout;
};

bool generate_fragment_wrapper(const ShaderInterface& iface, const FragmentHelperUse& helpers,
                               const FragmentWrapperOptions& options, FragmentWrapper* out, std::string* why);

}  // namespace pom::shader
