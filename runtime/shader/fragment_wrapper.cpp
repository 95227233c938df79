// Generation of the fragment compute wrapper (see fragment_wrapper.h).
#include "shader/fragment_wrapper.h"

#include <algorithm>
#include <iterator>
#include <sstream>

#include "records/fragment_records.h"
#include "records/quad_records.h"
#include "records/ring_records.h"
#include "records/texture_records.h"
#include "shader/fragment_lod.h"
#include "shader/texel_requests.h"

namespace pom::shader {
namespace {

const char* float_type(uint32_t n) {
  static const char* names[] = {"float", "vec2", "vec3", "vec4"};
  return names[n - 1];
}

// The two quads of one of lavapipe's 8-lane compute vectors (lanes 0-3 and 4-7, which are
// subgroup invocations 0-3 and 4-7: subgroupSize 8). An implicit-LOD 2D sample runs twice,
// the second time with the quads exchanged, so that every quad is sampled in lanes 0-3
// (rewrite_sample in fragment_rewriter.cpp says why):
//   pom_half_swap_<s>(v): the value of the lane 4 away (the other quad's same lane);
//   pom_half_merge_<s>(first, second): first in lanes 0-3, the other half's second in
//   lanes 4-7.
// s: f1, v2..v4 (float), i1, iv2..iv4 (int), u1, uv2..uv4 (uint).
void emit_vector_half_helpers(std::ostringstream& g, const FragmentWrapperOptions& options) {
  const bool subgroup = options.quad_operations == QuadOperations::subgroup;
  if (subgroup) {
    g << "#define POM_HALF_SWAP(v) subgroupShuffleXor(v, 4u)\n"
         "#define POM_HIGH_HALF ((gl_SubgroupInvocationID & 4u) != 0u)\n";
  } else {
    g << "uvec4 pom_exchange_half(uvec4 v) {\n"
         "  subgroupBarrier();\n"
         "  pom_share[gl_LocalInvocationIndex] = v;\n"
         "  subgroupBarrier();\n"
         "  return pom_share[gl_LocalInvocationIndex ^ 4u];\n"
         "}\n"
         "#define POM_HIGH_HALF ((gl_LocalInvocationIndex & 4u) != 0u)\n";
  }
  static const char* scalar[3] = {"float", "int", "uint"};
  static const char* vector[3] = {"vec", "ivec", "uvec"};
  static const char* prefix[3] = {"", "i", "u"};
  for (int k = 0; k < 3; ++k)
    for (uint32_t n = 1; n <= 4; ++n) {
      const std::string t = n == 1 ? scalar[k] : vector[k] + std::to_string(n);
      const std::string s = n == 1 ? std::string(k == 0 ? "f" : prefix[k]) + "1" : prefix[k] + ("v" + std::to_string(n));
      std::string swap;
      if (subgroup) {
        swap = "POM_HALF_SWAP(v)";
      } else {
        const std::string to_bits = k == 0 ? "floatBitsToUint(v)" : k == 1 ? (n == 1 ? "uint(v)" : "uvec" + std::to_string(n) + "(v)") : "v";
        const std::string pad = n == 1 ? ", 0u, 0u, 0u" : n == 2 ? ", 0u, 0u" : n == 3 ? ", 0u" : "";
        const std::string bits = "r." + std::string("xyzw").substr(0, n);
        const std::string from_bits = k == 0 ? "uintBitsToFloat(" + bits + ")" : k == 1 ? t + "(" + bits + ")" : bits;
        g << t << " pom_half_read_" << s << "(" << t << " v) { uvec4 r = pom_exchange_half(uvec4(" << to_bits << pad
          << ")); return " << from_bits << "; }\n";
        swap = "pom_half_read_" + s + "(v)";
      }
      g << t << " pom_half_swap_" << s << "(" << t << " v) { return " << swap << "; }\n";
      g << t << " pom_half_merge_" << s << "(" << t << " first, " << t << " second) { " << t
        << " o = pom_half_swap_" << s << "(second); return POM_HIGH_HALF ? o : first; }\n";
    }
}

// Quad helpers over T = float/vecN, on subgroup quad operations or shared memory.
void emit_quad_helpers(std::ostringstream& g, const FragmentWrapperOptions& options) {
  if (options.quad_operations == QuadOperations::subgroup) {
    g << "#define POM_QUAD_READ(v, lane) subgroupQuadBroadcast(v, lane)\n"
         "#define POM_SWAP_X(v) subgroupQuadSwapHorizontal(v)\n"
         "#define POM_SWAP_Y(v) subgroupQuadSwapVertical(v)\n";
  } else {
    // The quad's 4 lanes are consecutive in one subgroup; subgroupBarrier orders the
    // shared-memory exchange within it.
    g << "shared uvec4 pom_share[" << kFragmentWrapperLocalSize << "];\n"
      << "uvec4 pom_exchange(uvec4 v, uint from_lane) {\n"
         "  subgroupBarrier();\n"
         "  pom_share[gl_LocalInvocationIndex] = v;\n"
         "  subgroupBarrier();\n"
         "  return pom_share[(gl_LocalInvocationIndex & ~3u) + from_lane];\n"
         "}\n";
    for (uint32_t n = 1; n <= 4; ++n) {
      std::string t = float_type(n);
      std::string widen = n == 1 ? "uvec4(floatBitsToUint(v), 0u, 0u, 0u)"
                                 : "uvec4(floatBitsToUint(v)" + std::string(n == 2 ? ", 0u, 0u" : n == 3 ? ", 0u" : "") + ")";
      std::string narrow = n == 1 ? "uintBitsToFloat(r.x)" : "uintBitsToFloat(r." + std::string("xyzw").substr(0, n) + ")";
      g << t << " pom_read(" << t << " v, uint lane) { uvec4 r = pom_exchange(" << widen << ", lane); return " << narrow
        << "; }\n";
    }
    g << "#define POM_QUAD_READ(v, lane) pom_read(v, lane)\n"
         "#define POM_SWAP_X(v) pom_read(v, pom_lane ^ 1u)\n"
         "#define POM_SWAP_Y(v) pom_read(v, pom_lane ^ 2u)\n";
  }
  for (uint32_t n = 1; n <= 4; ++n) {
    std::string t = float_type(n), s = n == 1 ? "f1" : "v" + std::to_string(n);
    // Fine differences per row (right - left) and per column (bottom - top).
    g << t << " pom_dpdx_" << s << "(" << t << " v) { " << t
      << " o = POM_SWAP_X(v); return (pom_lane & 1u) != 0u ? v - o : o - v; }\n";
    g << t << " pom_dpdy_" << s << "(" << t << " v) { " << t
      << " o = POM_SWAP_Y(v); return (pom_lane & 2u) != 0u ? v - o : o - v; }\n";
    g << t << " pom_fwidth_" << s << "(" << t << " v) { return abs(pom_dpdx_" << s << "(v)) + abs(pom_dpdy_" << s
      << "(v)); }\n";
    // llvmpipe's LOD gradients: from the top-left pixel of the quad.
    g << t << " pom_gradx_" << s << "(" << t << " v) { return POM_QUAD_READ(v, 1u) - POM_QUAD_READ(v, 0u); }\n";
    g << t << " pom_grady_" << s << "(" << t << " v) { return POM_QUAD_READ(v, 2u) - POM_QUAD_READ(v, 0u); }\n";
  }
  emit_vector_half_helpers(g, options);
}

std::string bits_of(const std::string& expr, ScalarKind kind) {
  if (kind == ScalarKind::f32) return "floatBitsToUint(" + expr + ")";
  if (kind == ScalarKind::i32) return "uint(" + expr + ")";
  return expr;
}

}  // namespace

bool operator==(const FragmentOutputLayout& a, const FragmentOutputLayout& b) {
  return a.color_locations == b.color_locations && a.color_declared == b.color_declared &&
         a.dual_source == b.dual_source && a.src1_word == b.src1_word &&
         std::equal(std::begin(a.color_kind), std::end(a.color_kind), std::begin(b.color_kind)) &&
         a.input_slots == b.input_slots &&
         std::equal(std::begin(a.interpolation), std::end(a.interpolation), std::begin(b.interpolation)) &&
         a.pixel_words == b.pixel_words && a.depth_word == b.depth_word && a.sample_mask_word == b.sample_mask_word &&
         a.status_word == b.status_word && a.writes_depth == b.writes_depth &&
         a.writes_sample_mask == b.writes_sample_mask && a.point_coord == b.point_coord &&
         a.reads_front_facing == b.reads_front_facing && a.input_attachments == b.input_attachments &&
         a.simd_quad_pairs == b.simd_quad_pairs;
}

bool generate_fragment_wrapper(const ShaderInterface& iface, const FragmentHelperUse& helpers,
                               const FragmentWrapperOptions& options, FragmentWrapper* out, std::string* why) {
  FragmentOutputLayout layout;
  // EarlyFragmentTests: lavapipe tests and writes depth and stencil before the shader, so
  // a fragment the shader then drops (discard, demote, gl_SampleMask) has still written
  // them, which the machine's fragment processors, testing after shading, cannot do.
  if (iface.early_fragment_tests && helpers.discards) {
    *why = "unsupported: discard or demote with EarlyFragmentTests (depth and stencil are written before the shader)";
    return false;
  }
  if (iface.early_fragment_tests && iface.find_builtin(spv::BuiltIn::SampleMask, false, nullptr)) {
    *why = "unsupported: gl_SampleMask written with EarlyFragmentTests (depth and stencil are written before the shader)";
    return false;
  }
  for (const ShaderInterface::LeafRef& ref : iface.leaves(true)) {
    if (ref.leaf->location >= 32) {
      *why = "unsupported: fragment input location beyond 31";
      return false;
    }
    layout.input_slots = std::max(layout.input_slots, ref.leaf->location + 1);
    layout.interpolation[ref.leaf->location] = ref.leaf->interpolation;
  }
  for (const ShaderInterface::LeafRef& ref : iface.leaves(false)) {
    if (ref.leaf->index == 1) {
      layout.dual_source = true;  // location 0, float (interface_rewriter.cpp)
      continue;
    }
    if (ref.leaf->location >= 8) {
      *why = "unsupported: colour output location beyond 7";
      return false;
    }
    layout.color_locations = std::max(layout.color_locations, ref.leaf->location + 1);
    layout.color_kind[ref.leaf->location] = ref.leaf->kind;
    layout.color_declared |= 1u << ref.leaf->location;
  }
  layout.point_coord = iface.find_builtin(spv::BuiltIn::PointCoord, true, nullptr) != nullptr;
  layout.reads_front_facing = iface.find_builtin(spv::BuiltIn::FrontFacing, true, nullptr) != nullptr;
  layout.simd_quad_pairs = helpers.cube_maps || helpers.simd_quad_pairs;
  layout.src1_word = 4 * layout.color_locations;
  layout.depth_word = layout.src1_word + (layout.dual_source ? 4 : 0);
  layout.sample_mask_word = layout.depth_word + 1;
  layout.status_word = layout.depth_word + 2;
  layout.pixel_words = layout.depth_word + 4;
  const uint32_t primitive_words = layout.primitive_words();

  std::ostringstream g;
  const uint32_t set = options.layer_set;
  g << "#version 450\n"
       "// Generated by pom_shader: fragment wrapper.\n"
       "#extension GL_KHR_shader_subgroup_basic : require\n"
       "#extension GL_KHR_shader_subgroup_quad : require\n"
       "#extension GL_KHR_shader_subgroup_ballot : require\n"
    << (iface.vulkan_memory_model ? kVulkanMemoryModelGlsl : "")
    << (options.quad_operations == QuadOperations::subgroup ? "#extension GL_KHR_shader_subgroup_shuffle : require\n" : "")
    << "layout(local_size_x = "
    << kFragmentWrapperLocalSize << ") in;\n"
    << iface.glsl_structs;
  for (const InterfaceVariable& v : iface.variables) {
    g << v.glsl_type << " " << v.link_name << v.glsl_suffix << ";\n";
    out->imported_variables.push_back(v.link_name);
  }
  g << "uint pom_lane;\nbool pom_discarded;\nbool pom_helper;\nivec2 pom_pixel;\n";
  // The pixel's window coordinates, for input-attachment fetches.
  g << "ivec2 pom_pixel_coord() { return pom_pixel; }\n";
  layout.input_attachments = helpers.input_attachments;
  g << "void pom_entry() {}\n";
  static_assert(records::kParamsQuadCount == 0 && records::kParamsPipelines == 1 && records::kParamsAttachments == 2 &&
                    records::kParamsSecondSource == 3 && records::kParamsTexelRequests == 4,
                "PomFragmentParams declares the words of records/texture_records.h in this order");
  g << "layout(set = " << set
    << ", binding = 0, std430) buffer PomFragmentParams { uint quad_count; uint pipelines; uint attachments; "
       "uint second_source; uint texel_requests[]; } pom_params;\n"
    << "layout(set = " << set << ", binding = 1, std430) buffer PomQuads { uvec4 quads[]; } pom_quads;\n"
    // The primitive table and the output as uvec4s (word w: element w / 4, component
    // w % 4): a plane's three coefficients and a pixel's colour or depth block are one
    // load or store, where llvmpipe runs each storage access as a loop over the lanes.
    << "layout(set = " << set << ", binding = 2, std430) readonly buffer PomPrimitives { uvec4 v[]; } pom_prims;\n"
    << "uint pom_prim_word(uint i) { return pom_prims.v[i >> 2u][i & 3u]; }\n"
    // The fragment rings: each quad's shaded record goes into the entry the gather took.
    << "layout(set = " << set << ", binding = 3, std430) writeonly buffer PomFragmentRings { uvec4 v[]; } pom_rings;\n";
  emit_quad_helpers(g, options);
  g << "bool pom_counts_texels;\n";  // the lane is in the quad list (texel_requests.h)
  emit_texel_request_helpers(g, helpers.functions, options.quad_operations == QuadOperations::subgroup);

  const InterfaceBuiltin* helper_builtin = nullptr;
  const InterfaceVariable* helper_var = iface.find_builtin(spv::BuiltIn::HelperInvocation, true, &helper_builtin);
  g << "void pom_demote() {\n  pom_discarded = true;\n  pom_helper = true;\n";
  if (helper_var) g << "  " << helper_var->link_name << helper_builtin->access << " = true;\n";
  g << "}\nbool pom_is_helper() { return pom_helper; }\n";
  out->exported_functions = helpers.functions;

  // Exactly rounded fma(a, b, c) in fp32 (llvmpipe's interpolation fuses): the double
  // product is exact; the double sum is rounded to odd so the final rounding to float
  // is correct.
  g << "float pom_fma(float a, float b, float c) {\n"
       "  precise double p = double(a) * double(b);\n"
       "  precise double s = p + double(c);\n"
       "  precise double bb = s - p;\n"
       "  precise double err = (p - (s - bb)) + (double(c) - bb);\n"
       "  if (err != 0.0lf) {\n"
       "    uvec2 w = unpackDouble2x32(s);\n"
       "    if ((w.x & 1u) == 0u) {\n"
       "      bool away = (err > 0.0lf) == (s > 0.0lf);\n"
       "      uint lo = away ? w.x + 1u : w.x - 1u;\n"
       "      uint hi = w.y + ((away && lo == 0u) ? 1u : 0u) - ((!away && w.x == 0u) ? 1u : 0u);\n"
       "      s = packDouble2x32(uvec2(lo, hi));\n"
       "    }\n"
       "  }\n"
       "  return float(s);\n"
       "}\n";
  emit_lod_helpers(g, helpers.functions, options);
  // A plane starts at a multiple of 4 words (FragmentOutputLayout: the header, then 4
  // words a component).
  g << "float pom_plane(uint at, float x, float y) {\n"
       "  uvec4 plane = pom_prims.v[at >> 2u];\n"
       "  float a0 = uintBitsToFloat(plane.x);\n"
       "  float dadx = uintBitsToFloat(plane.y);\n"
       "  float dady = uintBitsToFloat(plane.z);\n"
       "  return pom_fma(dady, y, pom_fma(dadx, x, a0));\n"
       "}\n";

  // The app's inputs are opaque values natively (loads of interpolated inputs), so
  // lavapipe's compiler cannot combine the app's arithmetic with how they were computed.
  // Here they are computed in the same shader, and NIR's inexact algebraic rewrites
  // reached into that computation and changed results by an ulp (measured: (a * w) * 1.5
  // reassociated; a sum of a precise fma and normalize(v).x of smooth inputs, 546
  // pixels, even with the input's own multiply precise). Every computed input therefore
  // goes through pom_opaque: an xor with a zero the compiler cannot know (the quad count
  // shifted right by 31: a quad buffer cannot hold 2^31 quads), which changes no bits.
  g << "uint pom_opaque_zero;\n"
       "float pom_opaque(float v) { return uintBitsToFloat(floatBitsToUint(v) ^ pom_opaque_zero); }\n";
  // A smooth input: the plane's a/w times w, one rounded multiply.
  g << "float pom_smooth(uint at, float x, float y, float w) {\n"
       "  precise float v = pom_plane(at, x, y) * w;\n"
       "  return pom_opaque(v);\n"
       "}\n";

  g << "void main() {\n"
       "  uint id = gl_GlobalInvocationID.x;\n"
       "  uint quad = id >> 2u;\n"
       // Lanes past the last quad run as helpers of a copy of it instead of returning:
       // quad operations always see full quads (subgroup and shared-memory quad
       // operations then never read an inactive lane).
       "  bool pom_valid = quad < pom_params.quad_count;\n"
       "  if (!pom_valid) quad = pom_params.quad_count - 1u;\n"
       "  pom_counts_texels = pom_valid;\n"
       "  pom_lane = gl_SubgroupInvocationID & 3u;\n"
       "  uvec4 q = pom_quads.quads[quad];\n"
       // The wrapper quad's words (records/texture_records.h).
    << "  uint pom_position = q[" << records::kWrapperQuadPosition << "], pom_sequence = q["
    << records::kWrapperQuadSequence << "];\n"
    << "  uint pom_quad_flags = q[" << records::kWrapperQuadFlags << "], pom_quad_entry = q["
    << records::kWrapperQuadEntry << "];\n"
       "  uint px = (pom_position & 0xffffu) + (pom_lane & 1u), py = (pom_position >> 16u) + (pom_lane >> 1u);\n"
       "  pom_pixel = ivec2(px, py);\n"
       "  uint prim = pom_sequence * "
    << primitive_words
    << "u;\n"
       "  bool covered = pom_valid && ((pom_quad_flags >> pom_lane) & 1u) != 0u;\n"
       "  pom_helper = !covered;\n"
       "  pom_discarded = false;\n"
       "  pom_opaque_zero = pom_params.quad_count >> 31u;\n"
       "  float x = float(px), y = float(py);\n"
       "  float oow = pom_plane(prim + 8u, x, y);\n"
       "  precise float w = 1.0 / oow;\n";
  for (const InterfaceVariable& v : iface.variables) {
    if (!v.is_input) continue;
    for (const InterfaceBuiltin& b : v.builtins) {
      std::string target = v.link_name + b.access;
      switch (b.builtin) {
        case spv::BuiltIn::FragCoord:
          g << "  " << target
            << " = vec4(pom_opaque(x + 0.5), pom_opaque(y + 0.5), pom_opaque(pom_plane(prim + 4u, x, y)), "
               "pom_opaque(oow));\n";
          break;
        case spv::BuiltIn::FrontFacing: g << "  " << target << " = (pom_prim_word(prim) & 1u) != 0u;\n"; break;
        case spv::BuiltIn::PrimitiveId: g << "  " << target << " = int(pom_prim_word(prim + 1u));\n"; break;
        case spv::BuiltIn::HelperInvocation: g << "  " << target << " = pom_helper;\n"; break;
        case spv::BuiltIn::PointCoord: {
          // llvmpipe's texcoord_coef with perspective: each plane term times 1/w (the
          // point's constant 1/w plane), evaluated, then times w.
          const std::string at = "prim + " + std::to_string(layout.point_coord_word()) + "u";
          g << "  {\n"
               "    float oow0 = uintBitsToFloat(pom_prim_word(prim + 8u));\n"
               "    precise float pc[6];\n"
               "    for (uint i = 0u; i < 6u; ++i) pc[i] = uintBitsToFloat(pom_prim_word("
            << at
            << " + i)) * oow0;\n"
               "    precise float s = pom_fma(pc[2], y, pom_fma(pc[1], x, pc[0])) * w;\n"
               "    precise float t = pom_fma(pc[5], y, pom_fma(pc[4], x, pc[3])) * w;\n"
               "    "
            << target << " = vec2(pom_opaque(s), pom_opaque(t));\n  }\n";
          break;
        }
        default: *why = "unsupported: fragment input builtin " + std::to_string(uint32_t(b.builtin)); return false;
      }
    }
    for (const InterfaceLeaf& leaf : v.leaves) {
      std::string target = v.link_name + leaf.access;
      std::string values;
      for (uint32_t c = 0; c < leaf.count; ++c) {
        uint32_t at = kFragmentPrimitiveHeaderWords + 16 * leaf.location + 4 * (leaf.component + c);
        std::string plane = "prim + " + std::to_string(at) + "u";
        std::string value;
        if (leaf.interpolation == Interpolation::flat || leaf.kind != ScalarKind::f32) {
          std::string bits = "pom_prim_word(" + plane + ")";
          value = leaf.kind == ScalarKind::f32 ? "uintBitsToFloat(" + bits + ")"
                  : leaf.kind == ScalarKind::i32 ? "int(" + bits + ")"
                                                 : bits;
        } else if (leaf.interpolation == Interpolation::noperspective) {
          value = "pom_opaque(pom_plane(" + plane + ", x, y))";
        } else {
          value = "pom_smooth(" + plane + ", x, y, w)";
        }
        values += (c ? ", " : "") + value;
      }
      const char* prefix = leaf.kind == ScalarKind::i32 ? "i" : leaf.kind == ScalarKind::u32 ? "u" : "";
      if (leaf.count == 1)
        g << "  " << target << " = " << values << ";\n";
      else
        g << "  " << target << " = " << prefix << "vec" << leaf.count << "(" << values << ");\n";
    }
  }
  // Outputs start at zero so unwritten ones are deterministic.
  const InterfaceBuiltin* depth = nullptr;
  const InterfaceBuiltin* mask = nullptr;
  // With EarlyFragmentTests the shader's gl_FragDepth has no effect (Vulkan, "Early
  // Fragment Tests"): the tests and the depth write take the interpolated depth.
  const InterfaceVariable* depth_var =
      iface.early_fragment_tests ? nullptr : iface.find_builtin(spv::BuiltIn::FragDepth, false, &depth);
  const InterfaceVariable* mask_var = iface.find_builtin(spv::BuiltIn::SampleMask, false, &mask);
  for (const ShaderInterface::LeafRef& ref : iface.leaves(false)) {
    const char* prefix = ref.leaf->kind == ScalarKind::i32 ? "i" : ref.leaf->kind == ScalarKind::u32 ? "u" : "";
    const char* scalar = ref.leaf->kind == ScalarKind::i32 ? "int" : ref.leaf->kind == ScalarKind::u32 ? "uint" : "float";
    if (ref.leaf->count == 1)
      g << "  " << ref.variable->link_name << ref.leaf->access << " = " << scalar << "(0);\n";
    else
      g << "  " << ref.variable->link_name << ref.leaf->access << " = " << prefix << "vec" << ref.leaf->count << "(0);\n";
  }
  if (depth_var) g << "  " << depth_var->link_name << depth->access << " = pom_plane(prim + 4u, x, y);\n";
  if (mask_var) g << "  " << mask_var->link_name << mask->access << "[0] = -1;\n";
  g << "  pom_entry();\n";
  layout.writes_depth = depth_var != nullptr;
  layout.writes_sample_mask = mask_var != nullptr;
  // The quad's pixels that survive: covered, not discarded, bit 0 of gl_SampleMask when the
  // shader writes it (one sample). Every lane takes part in the ballot (helpers included).
  g << "  bool pom_alive = covered && !pom_discarded"
    << (mask_var ? " && (uint(" + mask_var->link_name + mask->access + "[0]) & 1u) != 0u" : std::string()) << ";\n"
    << "  uint pom_coverage = (subgroupBallot(pom_alive).x >> (gl_SubgroupInvocationID & ~3u)) & 15u;\n"
    << "  if (!pom_valid || pom_quad_entry == 0u) return;\n";  // no entry: a quad pair's uncovered partner
  // The shaded record (records/fragment_records.h) into the entry: colour block c from the
  // shader's location c (zeros where it writes none), the second source after them, the
  // depth, and the header (lane 0 of the quad). Colour words no output covers (components
  // past a vector's size) are zero, as llvmpipe's output storage starts.
  const auto output_word = [&layout](const InterfaceLeaf& leaf) {
    return (leaf.index == 1 ? layout.src1_word : 4 * leaf.location) + leaf.component;
  };
  std::vector<std::string> words(layout.pixel_words, "0u");
  for (const ShaderInterface::LeafRef& ref : iface.leaves(false)) {
    uint32_t word = output_word(*ref.leaf);
    std::string expr = ref.variable->link_name + ref.leaf->access;
    for (uint32_t c = 0; c < ref.leaf->count; ++c) {
      std::string element = ref.leaf->count == 1 ? expr : expr + "[" + std::to_string(c) + "]";
      words[word + c] = bits_of(element, ref.leaf->kind);
    }
  }
  const auto vector = [&words](uint32_t first) {
    return "uvec4(" + words[first] + ", " + words[first + 1] + ", " + words[first + 2] + ", " + words[first + 3] + ")";
  };
  g << "  uint pom_entry_word = pom_quad_entry - 1u;\n"
       "  uint pom_colors = (pom_entry_word + "
    << records::kShadedWordColor << "u) >> 2u;\n"
    << "  uint pom_attachments = pom_params.attachments;\n";
  constexpr uint32_t kBlockVectors = records::kShadedColorWords / 4;
  for (uint32_t c = 0; c < layout.color_locations; ++c)
    g << "  if (pom_attachments > " << c << "u) pom_rings.v[pom_colors + " << kBlockVectors * c << "u + pom_lane] = "
      << vector(4 * c) << ";\n";
  g << "  for (uint a = " << layout.color_locations << "u; a < pom_attachments; ++a) pom_rings.v[pom_colors + "
    << kBlockVectors << "u * a + pom_lane] = uvec4(0u);\n";
  if (layout.dual_source)
    g << "  if (pom_params.second_source != 0u) pom_rings.v[pom_colors + " << kBlockVectors
      << "u * pom_attachments + pom_lane] = " << vector(layout.src1_word) << ";\n";
  const std::string depth_bits =
      "floatBitsToUint(" + (depth_var ? depth_var->link_name + depth->access : std::string("pom_plane(prim + 4u, x, y)")) +
      ")";
  g << "  pom_rings.v[(pom_entry_word + " << records::kShadedWordDepth << "u) >> 2u][pom_lane] = " << depth_bits << ";\n";
  g << "  if (pom_lane == 0u) {\n"
       "    uint blocks = pom_attachments + (pom_params.second_source != 0u ? 1u : 0u);\n"
       "    uint flags = pom_coverage | (pom_quad_flags & "
    << records::kQuadFlagFrontFacing << "u);\n"
    // pom_shaded_quad_header_sized (records/fragment_records.h) of the record's words.
    << "    uint header = " << records::kRecordShadedQuad << "u | ((" << records::kShadedWordColor << "u + "
    << records::kShadedColorWords << "u * blocks) << " << records::kHeaderSizeShift << "u) | (flags << "
    << records::kHeaderFlagsShift << "u);\n";
  static_assert(records::kShadedWordHeader == 0 && records::kShadedWordSequence == 1 &&
                    records::kShadedWordPosition == 2 && records::kShadedWordPrimitiveId == 3,
                "the shaded record's first uvec4");
  g << "    pom_rings.v[pom_entry_word >> 2u] = uvec4(header, pom_sequence, pom_position, pom_prims.v[(prim >> 2u)].y);\n"
       "    pom_quads.quads[quad][" << records::kWrapperQuadEntry << "] = 0u;  // the slot shades nothing until the gather fills it again\n"
       "  }\n";
  g << "}\n";
  out->glsl = g.str();
  out->layout = layout;
  return true;
}

}  // namespace pom::shader
