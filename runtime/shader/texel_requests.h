// Texel requests by owning pipeline, for the statistics (paper 3.4, DESIGN.md section 8):
// Pomegranate spreads texture memory over all pipelines in blocks of 4x4 texels, and a
// texture processor that misses its cache requests the block from the pipeline that owns
// it. The rewriter calls pom_texel_request_d<N>(P, size, levels, bias) after every
// implicit-LOD sample it rewrites (fragment_rewriter.cpp); the GLSL helper emitted here
// estimates the sample's mip level from the quad's gradients (rho as llvmpipe takes it,
// an exact log2, nearest level; the statistics need the block, not the driver's bits),
// finds the 4x4 block (4x4x1 for 3D textures, one slice deep) of the texel under P at
// that level (wrapped into the texture, as REPEAT addressing does), and counts one
// request per distinct block of the quad — a texture cache that holds one quad's blocks,
// so reuse between quads is not modelled and the count bounds the paper's misses from
// above — to the pipeline owning the block: a hash of the block's index within its level
// plus a per-level offset, modulo n (a plain index modulo n would let the x block alone
// decide the owner whenever a row holds a multiple of n blocks). Counts go to PomFragmentParams::texel_requests[owner]
// (fragment_wrapper.h). Lanes past the quad list do not count; helper lanes of a quad do
// (the hardware fetches for them). Cube maps and explicit-LOD samples are not counted.
//
// The helper has no loops (a loop would count against lavapipe's per-invocation loop
// limit inside the app's own shader, compute_shaders/loop_budget.glsl) and changes
// nothing the shader can see.
//
// Header-only (inline), included by fragment_wrapper.cpp, the one user.
#pragma once

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace pom::shader {

inline std::string texel_request_helper(uint32_t dims) { return "pom_texel_request_d" + std::to_string(dims); }

// Emits the quad-unique block counter and the pom_texel_request_d<N> helpers `functions`
// names. Needs the quad helpers (POM_QUAD_READ, pom_lane) and pom_counts_texels.
inline void emit_texel_request_helpers(std::ostringstream& g, const std::vector<std::string>& functions,
                                       bool subgroup_quads) {
  std::vector<uint32_t> dims;
  for (const std::string& f : functions) {
    unsigned d = 0;
    if (std::sscanf(f.c_str(), "pom_texel_request_d%u", &d) == 1 && d >= 1 && d <= 3) dims.push_back(d);
  }
  if (dims.empty()) return;
  if (subgroup_quads)
    g << "#define pom_quad_read_u(v, lane) subgroupQuadBroadcast(v, lane)\n";  // lane: a constant
  else
    g << "uint pom_quad_read_u(uint v, uint lane) { return pom_exchange(uvec4(v, 0u, 0u, 0u), lane).x; }\n";
  // Every lane reads every lane's key (quad operations in uniform control flow), then
  // counts its block unless a lower lane of the quad has the same one.
  g << "void pom_count_texel_block(uint key) {\n"
       "  uint k0 = pom_quad_read_u(key, 0u), k1 = pom_quad_read_u(key, 1u), k2 = pom_quad_read_u(key, 2u);\n"
       "  bool first = pom_lane == 0u || (k0 != key && (pom_lane == 1u || (k1 != key && (pom_lane == 2u || k2 != key))));\n"
       "  uint h = key;\n"  // mixed, so that every bit of the block index decides the owner
       "  h ^= h >> 16u; h *= 0x7feb352du; h ^= h >> 15u; h *= 0x846ca68bu; h ^= h >> 16u;\n"
       "  if (first && pom_counts_texels) atomicAdd(pom_params.texel_requests[h % pom_params.pipelines], 1u);\n"
       "}\n";
  for (uint32_t d : dims) {
    const std::string v = d == 1 ? "float" : "vec" + std::to_string(d);
    const std::string iv = d == 1 ? "int" : "ivec" + std::to_string(d);
    const std::string s = d == 1 ? "f1" : "v" + std::to_string(d);
    g << "void pom_texel_request_d" << d << "(" << v << " P, " << iv << " size, int levels, float bias) {\n"
      << "  " << v << " dx = pom_gradx_" << s << "(P) * " << v << "(size), dy = pom_grady_" << s << "(P) * " << v
      << "(size);\n"
      << "  float rho2 = max(dot(dx, dx), dot(dy, dy));\n"
         "  float lod = rho2 > 0.0 ? 0.5 * log2(rho2) + bias : bias;\n"
         "  int level = clamp(int(floor(lod + 0.5)), 0, max(levels - 1, 0));\n"
      << "  " << iv << " level_size = max(size >> level, " << iv << "(1));\n"
      << "  " << iv << " texel = min(" << iv << "(fract(P) * " << v << "(level_size)), level_size - 1);\n"
      << "  " << iv << " block = texel >> 2;\n";
    if (d == 1) {
      g << "  uint index = uint(block);\n";
    } else if (d == 2) {
      g << "  uint index = uint(block.x + ((level_size.x + 3) >> 2) * block.y);\n";
    } else {
      // 4x4x1 blocks: every slice of a 3D texture is blocked like a 2D one.
      g << "  uint index = uint(block.x + ((level_size.x + 3) >> 2) * (block.y + ((level_size.y + 3) >> 2) * texel.z));\n";
    }
    g << "  pom_count_texel_block(index + uint(level) * 0x9e3779b1u);\n"
         "}\n";
  }
}

}  // namespace pom::shader
