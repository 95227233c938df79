// The fuzzer's scenes: generation from a seed, description, rendering and reduction
// (fuzz_scene.h).
#include "fuzz_scene.h"

#include <algorithm>
#include <random>
#include <sstream>

#include "fuzz_flat.frag.h"
#include "fuzz_noperspective.frag.h"
#include "fuzz_overflow.frag.h"
#include "fuzz_point.vert.h"

namespace pom::fuzz {

namespace {

using scenes::ColorVertex;

class Random {
 public:
  explicit Random(uint32_t seed) : engine_(seed) {}
  float uniform(float a, float b) { return std::uniform_real_distribution<float>(a, b)(engine_); }
  uint32_t below(uint32_t n) { return std::uniform_int_distribution<uint32_t>(0, n - 1)(engine_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(engine_); }
  template <typename T>
  T pick(const std::vector<T>& items) {
    return items[below(static_cast<uint32_t>(items.size()))];
  }

 private:
  std::mt19937 engine_;
};

bool is_float_target(VkFormat f) { return f == VK_FORMAT_R16G16B16A16_SFLOAT || f == VK_FORMAT_R32G32B32A32_SFLOAT; }
bool is_srgb(VkFormat f) { return f == VK_FORMAT_R8G8B8A8_SRGB; }
bool is_triangles(VkPrimitiveTopology t) {
  return t == VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST || t == VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP ||
         t == VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN;
}
// Vertices of one primitive of a list topology (strips and fans drop one vertex at a time).
uint32_t list_primitive_vertices(VkPrimitiveTopology t) {
  switch (t) {
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST: return 3;
    case VK_PRIMITIVE_TOPOLOGY_LINE_LIST: return 2;
    case VK_PRIMITIVE_TOPOLOGY_POINT_LIST: return 1;
    default: return 0;
  }
}
uint32_t minimum_vertices(VkPrimitiveTopology t) {
  return is_triangles(t) ? 3u : t == VK_PRIMITIVE_TOPOLOGY_POINT_LIST ? 1u : 2u;
}

VkStencilOpState random_stencil(Random& rng) {
  VkStencilOpState s{};
  s.failOp = VkStencilOp(rng.below(8));
  s.passOp = VkStencilOp(rng.below(8));
  s.depthFailOp = VkStencilOp(rng.below(8));
  s.compareOp = VkCompareOp(rng.below(8));
  s.compareMask = rng.chance(0.6) ? 0xffu : rng.below(256);
  s.writeMask = rng.chance(0.6) ? 0xffu : rng.below(256);
  s.reference = rng.below(256);
  return s;
}

FuzzDraw random_draw(Random& rng, const FuzzScene& scene, const FuzzOptions& options) {
  FuzzDraw d;
  const std::vector<VkPrimitiveTopology> topologies = {
      VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP,
      VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN,  VK_PRIMITIVE_TOPOLOGY_LINE_LIST,     VK_PRIMITIVE_TOPOLOGY_LINE_STRIP,
      VK_PRIMITIVE_TOPOLOGY_POINT_LIST};
  d.topology = rng.pick(topologies);
  uint32_t count = 0;
  switch (d.topology) {
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST: count = 3 * (1 + rng.below(8)); break;
    case VK_PRIMITIVE_TOPOLOGY_LINE_LIST: count = 2 * (1 + rng.below(8)); break;
    case VK_PRIMITIVE_TOPOLOGY_POINT_LIST: count = 1 + rng.below(20); break;
    case VK_PRIMITIVE_TOPOLOGY_LINE_STRIP: count = 2 + rng.below(9); break;
    default: count = 3 + rng.below(10); break;
  }
  const bool floating = is_float_target(scene.color_format);
  const bool wide = rng.chance(0.25);  // colours outside [0, 1]
  // Float targets: sometimes values beyond the half-float range (65504), whose blends and
  // conversions overflow.
  const float huge = floating && rng.chance(0.15) ? rng.uniform(1e3f, 1e6f) : 1.0f;
  for (uint32_t i = 0; i < count; ++i) {
    ColorVertex v;
    v.x = rng.uniform(-1.3f, 1.3f);
    v.y = rng.uniform(-1.3f, 1.3f);
    v.z = rng.uniform(-0.1f, 1.1f);
    const float lo = wide ? (floating ? -2.0f : -0.5f) : 0.0f, hi = wide ? (floating ? 4.0f : 1.5f) : 1.0f;
    v.r = rng.uniform(lo, hi);
    v.g = rng.uniform(lo, hi);
    v.b = rng.uniform(lo, hi);
    v.a = rng.uniform(lo, hi);
    v.r *= huge;
    v.g *= huge;
    v.b *= huge;
    d.vertices.push_back(v);
  }
  d.cull = rng.chance(0.6) ? VkCullModeFlags(VK_CULL_MODE_NONE) : VkCullModeFlags(rng.below(4));
  d.front_face = rng.chance(0.5) ? VK_FRONT_FACE_COUNTER_CLOCKWISE : VK_FRONT_FACE_CLOCKWISE;
  if (is_triangles(d.topology) && rng.chance(0.2))
    d.polygon_mode = rng.chance(0.5) ? VK_POLYGON_MODE_LINE : VK_POLYGON_MODE_POINT;
  // One point size per POINT-mode draw (fuzz_point.vert takes it from alpha): the layer
  // refuses points the clipper makes on a triangle of differing sizes (geometry_stage.h).
  if (d.polygon_mode == VK_POLYGON_MODE_POINT)
    for (ColorVertex& v : d.vertices) v.a = d.vertices[0].a;
  const double interpolation = rng.uniform(0.0f, 1.0f);
  d.interpolation = interpolation < 0.6 ? Interpolation::smooth
                    : interpolation < 0.8 ? Interpolation::flat
                                          : Interpolation::noperspective;
  // Outputs that overflow (RGBA16F: beyond the half range, into blending too; issue 16
  // item 2 reported inf against finite there, which 400 seeds of this generator did not
  // reproduce).
  if (floating && rng.chance(0.15)) d.interpolation = Interpolation::overflow;
  if (scene.depth_format != VK_FORMAT_UNDEFINED) {
    d.depth_test = rng.chance(0.7);
    d.depth_write = rng.chance(0.6);
    d.depth_compare = VkCompareOp(rng.below(8));
    // Depth bias differs by 1-2 LSB (D24) or ULP (D32) over part of a triangle, seen on
    // clipped ones (seeds 4, 113, 201 with include_open; open, issue 16): left out unless
    // include_open.
    if (is_triangles(d.topology) && options.include_open && rng.chance(0.2)) {
      d.depth_bias = true;
      d.bias_constant = rng.uniform(-4.0f, 4.0f);
      d.bias_slope = rng.uniform(-2.0f, 2.0f);
    }
  }
  if (scene.depth_format == VK_FORMAT_D24_UNORM_S8_UINT && rng.chance(0.5)) {
    d.stencil_test = true;
    d.stencil_front = random_stencil(rng);
    d.stencil_back = rng.chance(0.5) ? d.stencil_front : random_stencil(rng);
  }
  d.blend = harness::opaque_blend();
  if (rng.chance(0.5)) {
    VkPipelineColorBlendAttachmentState& b = d.blend;
    b.blendEnable = VK_TRUE;
    b.srcColorBlendFactor = VkBlendFactor(rng.below(15));  // no dual-source factors
    b.dstColorBlendFactor = VkBlendFactor(rng.below(15));
    b.srcAlphaBlendFactor = VkBlendFactor(rng.below(15));
    b.dstAlphaBlendFactor = VkBlendFactor(rng.below(15));
    b.colorBlendOp = VkBlendOp(rng.below(5));
    b.alphaBlendOp = VkBlendOp(rng.below(5));
    for (float& c : d.blend_constants) c = rng.uniform(0.0f, 1.0f);
  }
  if (rng.chance(0.2)) d.blend.colorWriteMask = rng.below(16);
  if (!floating && !is_srgb(scene.color_format) && rng.chance(0.1)) {
    d.logic_op = true;
    d.logic = VkLogicOp(rng.below(16));
  }
  const float w = float(scene.width), h = float(scene.height);
  d.viewport = {0, 0, w, h, 0.0f, 1.0f};
  if (rng.chance(0.4)) {
    d.viewport.width = rng.uniform(0.2f * w, 1.5f * w);
    d.viewport.height = rng.uniform(0.2f * h, 1.5f * h);
    d.viewport.x = rng.uniform(-0.5f * w, 0.8f * w);
    d.viewport.y = rng.uniform(-0.5f * h, 0.8f * h);
  }
  if (rng.chance(0.15)) {  // negative height: y at the bottom edge
    d.viewport.y += d.viewport.height;
    d.viewport.height = -d.viewport.height;
  }
  if (rng.chance(0.3)) {
    d.viewport.minDepth = rng.uniform(0.0f, 1.0f);
    d.viewport.maxDepth = rng.chance(0.3) ? d.viewport.minDepth : rng.uniform(0.0f, 1.0f);  // reversed, narrow
  }
  d.scissor = {{0, 0}, {scene.width, scene.height}};
  if (rng.chance(0.3)) {
    d.scissor.offset = {int32_t(rng.below(scene.width)), int32_t(rng.below(scene.height))};
    d.scissor.extent = {1 + rng.below(scene.width), 1 + rng.below(scene.height)};
  }
  return d;
}

const char* format_name(VkFormat f) {
  switch (f) {
    case VK_FORMAT_R8G8B8A8_UNORM: return "R8G8B8A8_UNORM";
    case VK_FORMAT_B8G8R8A8_UNORM: return "B8G8R8A8_UNORM";
    case VK_FORMAT_R8G8B8A8_SRGB: return "R8G8B8A8_SRGB";
    case VK_FORMAT_R16G16B16A16_SFLOAT: return "R16G16B16A16_SFLOAT";
    case VK_FORMAT_R32G32B32A32_SFLOAT: return "R32G32B32A32_SFLOAT";
    case VK_FORMAT_D16_UNORM: return "D16_UNORM";
    case VK_FORMAT_D32_SFLOAT: return "D32_SFLOAT";
    case VK_FORMAT_D24_UNORM_S8_UINT: return "D24_UNORM_S8_UINT";
    case VK_FORMAT_UNDEFINED: return "none";
    default: return "other";
  }
}

harness::Scene as_scene(const FuzzScene& scene) {
  return {"fuzz_seed_" + std::to_string(scene.seed), "a random scene",
          [scene](harness::GpuContext& ctx) { return render_fuzz_scene(ctx, scene); }};
}

// Both sides differ (or one failed); a failure to render counts as a difference.
bool differs(const FuzzScene& scene) {
  try {
    harness::ContextOptions native, layered;
    layered.through_layer = true;
    const harness::Scene s = as_scene(scene);
    return !harness::compare_outputs_only(harness::render_scene(s, native).output,
                                          harness::render_scene(s, layered).output)
                .identical();
  } catch (const std::exception&) {
    return true;
  }
}

}  // namespace

FuzzScene generate_scene(uint32_t seed, const FuzzOptions& options) {
  Random rng(seed * 2654435761u + 12345u);
  FuzzScene s;
  s.seed = seed;
  s.width = 8 + rng.below(73);
  s.height = 8 + rng.below(73);
  const std::vector<VkFormat> colors = {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_UNORM,
                                        VK_FORMAT_R8G8B8A8_SRGB,  VK_FORMAT_R16G16B16A16_SFLOAT,
                                        VK_FORMAT_R32G32B32A32_SFLOAT};
  const std::vector<VkFormat> depths = {VK_FORMAT_UNDEFINED, VK_FORMAT_UNDEFINED, VK_FORMAT_D16_UNORM,
                                        VK_FORMAT_D32_SFLOAT, VK_FORMAT_D24_UNORM_S8_UINT};
  s.color_format = rng.pick(colors);
  s.depth_format = rng.pick(depths);
  // B8G8R8A8 without depth is llvmpipe's linear path (issue 16 item 1): the layer hands
  // such passes to the driver, and the run counts those fallbacks.
  for (float& c : s.clear.color) c = rng.uniform(0.0f, 1.0f);
  s.clear.depth = rng.chance(0.7) ? 1.0f : rng.uniform(0.0f, 1.0f);
  s.clear.stencil = rng.below(256);
  const uint32_t draws = 1 + rng.below(4);
  for (uint32_t i = 0; i < draws; ++i) s.draws.push_back(random_draw(rng, s, options));
  return s;
}

std::string describe(const FuzzScene& scene) {
  std::ostringstream o;
  o << "seed " << scene.seed << ": " << scene.width << "x" << scene.height << ", colour "
    << format_name(scene.color_format) << ", depth/stencil " << format_name(scene.depth_format) << ", clear ("
    << scene.clear.color[0] << ", " << scene.clear.color[1] << ", " << scene.clear.color[2] << ", "
    << scene.clear.color[3] << ") depth " << scene.clear.depth << " stencil " << scene.clear.stencil << "\n";
  for (size_t i = 0; i < scene.draws.size(); ++i) {
    const FuzzDraw& d = scene.draws[i];
    const VkPipelineColorBlendAttachmentState& b = d.blend;
    o << " draw " << i << ": topology " << int(d.topology) << ", " << d.vertices.size() << " vertices, cull "
      << d.cull << " front " << int(d.front_face) << " polygon " << int(d.polygon_mode) << ", interpolation "
      << (d.interpolation == Interpolation::smooth          ? "smooth"
          : d.interpolation == Interpolation::flat          ? "flat"
          : d.interpolation == Interpolation::noperspective ? "noperspective"
                                                            : "smooth, scaled to overflow")
      << ", depth test " << d.depth_test << " write " << d.depth_write << " op " << int(d.depth_compare);
    if (d.depth_bias) o << " bias " << d.bias_constant << "/" << d.bias_slope;
    if (d.stencil_test)
      o << ", stencil front ops " << d.stencil_front.failOp << d.stencil_front.passOp << d.stencil_front.depthFailOp
        << " cmp " << d.stencil_front.compareOp << " masks " << d.stencil_front.compareMask << "/"
        << d.stencil_front.writeMask << " ref " << d.stencil_front.reference << ", back ops " << d.stencil_back.failOp
        << d.stencil_back.passOp << d.stencil_back.depthFailOp << " cmp " << d.stencil_back.compareOp;
    o << ", blend " << b.blendEnable;
    if (b.blendEnable)
      o << " (" << b.srcColorBlendFactor << "," << b.dstColorBlendFactor << "," << b.colorBlendOp << " / "
        << b.srcAlphaBlendFactor << "," << b.dstAlphaBlendFactor << "," << b.alphaBlendOp << ")";
    o << " mask " << b.colorWriteMask;
    if (d.logic_op) o << ", logic op " << int(d.logic);
    o << ", viewport (" << d.viewport.x << ", " << d.viewport.y << ", " << d.viewport.width << ", " << d.viewport.height
      << ", " << d.viewport.minDepth << ".." << d.viewport.maxDepth << "), scissor (" << d.scissor.offset.x << ", "
      << d.scissor.offset.y << ", " << d.scissor.extent.width << ", " << d.scissor.extent.height << ")\n";
    for (const ColorVertex& v : d.vertices)
      o << "   (" << v.x << ", " << v.y << ", " << v.z << ") rgba (" << v.r << ", " << v.g << ", " << v.b << ", " << v.a
        << ")\n";
  }
  return o.str();
}

harness::SceneOutput render_fuzz_scene(harness::GpuContext& ctx, const FuzzScene& scene) {
  using namespace harness;
  scenes::RenderTarget target = scenes::create_render_target(ctx, scene.width, scene.height, scene.depth_format,
                                                             scene.color_format);
  const VkPhysicalDeviceFeatures features = scenes::device_features(ctx);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  VkShaderModule flat = create_shader(ctx, fuzz_flat_frag_spv);
  VkShaderModule noperspective = create_shader(ctx, fuzz_noperspective_frag_spv);
  VkShaderModule overflow = create_shader(ctx, fuzz_overflow_frag_spv);
  VkShaderModule point_vertex = create_shader(ctx, fuzz_point_vert_spv);
  std::vector<VkPipeline> pipelines;
  std::vector<Buffer> buffers;
  for (const FuzzDraw& d : scene.draws) {
    VkShaderModule fragment = d.interpolation == Interpolation::flat            ? flat
                              : d.interpolation == Interpolation::noperspective ? noperspective
                              : d.interpolation == Interpolation::overflow      ? overflow
                                                                                : VK_NULL_HANDLE;
    const bool points = d.topology == VK_PRIMITIVE_TOPOLOGY_POINT_LIST || d.polygon_mode == VK_POLYGON_MODE_POINT;
    PipelineBuilder builder = scenes::color_vertex_pipeline(ctx, layout, scene.width, scene.height, fragment,
                                                            points ? point_vertex : VK_NULL_HANDLE);
    builder.topology(d.topology)
        .cull(d.cull, d.front_face)
        .polygon_mode(features.fillModeNonSolid ? d.polygon_mode : VK_POLYGON_MODE_FILL)
        .depth(d.depth_test, d.depth_write, d.depth_compare)
        .blend(d.blend)
        .blend_constants(d.blend_constants[0], d.blend_constants[1], d.blend_constants[2], d.blend_constants[3])
        .logic_op(d.logic_op && features.logicOp, d.logic)
        .dynamic_state(VK_DYNAMIC_STATE_VIEWPORT)
        .dynamic_state(VK_DYNAMIC_STATE_SCISSOR)
        .render_pass(target.render_pass);
    if (d.stencil_test) builder.stencil(d.stencil_front, d.stencil_back);
    if (d.depth_bias) builder.depth_bias(d.bias_constant, d.bias_slope);
    pipelines.push_back(builder.build(ctx));
    buffers.push_back(create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, d.vertices));
  }
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    scenes::begin_render_pass(cmd, target, scene.clear);
    for (size_t i = 0; i < scene.draws.size(); ++i) {
      const FuzzDraw& d = scene.draws[i];
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines[i]);
      vkCmdSetViewport(cmd, 0, 1, &d.viewport);
      vkCmdSetScissor(cmd, 0, 1, &d.scissor);
      scenes::bind_vertex_buffer(cmd, buffers[i]);
      vkCmdDraw(cmd, static_cast<uint32_t>(d.vertices.size()), 1, 0, 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  return scenes::read_target(ctx, target);
}

bool scene_matches(const FuzzScene& scene, std::string* why) {
  const harness::OutputComparison c =
      harness::render_native_and_layer(as_scene(scene), "fuzz/seed_" + std::to_string(scene.seed));
  if (c.identical()) return true;
  if (why) *why = c.report();
  return false;
}

FuzzScene reduce_scene(const FuzzScene& scene, uint32_t budget) {
  FuzzScene best = scene;
  uint32_t spent = 0;
  const auto still_differs = [&](const FuzzScene& candidate) {
    if (spent >= budget) return false;
    ++spent;
    return differs(candidate);
  };
  // Whole draws first, then primitives from the back of each draw, then from the front.
  for (size_t i = best.draws.size(); i-- > 0 && best.draws.size() > 1;) {
    FuzzScene candidate = best;
    candidate.draws.erase(candidate.draws.begin() + long(i));
    if (still_differs(candidate)) best = candidate;
  }
  for (size_t i = 0; i < best.draws.size(); ++i) {
    for (bool from_front : {false, true}) {
      for (;;) {
        const FuzzDraw& d = best.draws[i];
        const uint32_t step = std::max(1u, list_primitive_vertices(d.topology));
        if (d.vertices.size() < minimum_vertices(d.topology) + step) break;
        FuzzScene candidate = best;
        std::vector<ColorVertex>& v = candidate.draws[i].vertices;
        if (from_front) v.erase(v.begin(), v.begin() + step);
        else v.resize(v.size() - step);
        if (!still_differs(candidate)) break;
        best = candidate;
      }
    }
  }
  return best;
}

}  // namespace pom::fuzz
