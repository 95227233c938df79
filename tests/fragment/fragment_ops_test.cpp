// The fragment processors' per-fragment operations and formats (issue 5 items 5-6;
// runtime/machine/fragment_state.h, compute_shaders/fragment_color.glsl) against native
// lavapipe drawing the same random triangles (texture_stage_scene.h) with the same
// Vulkan state: every blend factor and op family, separate colour / alpha, blend
// constants, write masks, the 16 logic ops, each colour format, 2 and 8 render targets,
// depth formats, and stencil tests and ops front and back. A case describes its state once
// as a machine::FragmentState; the native pipeline is built from the same values.
// Both sides start from the same cleared attachments (a native render pass that only
// clears, copied into the machine's image regions as the layer does), and every aspect of
// every attachment is compared byte for byte as vkCmdCopyImageToBuffer lays it out.
// sRGB targets are exact too: the kernel encodes with llvmpipe's rsqrt-based
// approximation of the sRGB curve on a table of the host CPU's rsqrtps, and decodes with
// its cubic (fragment_color.glsl). Only on a CPU whose rsqrtps cannot be tabulated
// (machine/host_rsqrt.h) does the kernel round the exact curve, and there the colour
// bytes of sRGB attachments may differ by 1 (never alpha).
// Not covered: depth bounds (lavapipe 22.3 has no depthBounds feature), dual-source
// blending (scenes dual_source_blending and dual_source_blending_float cover it end to
// end), vkCmdClearAttachments (not implemented yet).
#include <gtest/gtest.h>

#include "machine/host_rsqrt.h"

#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "distribution/pomegranate_policy.h"
#include "pipeline.h"
#include "resources.h"
#include "texture_stage_scene.h"
#include "varying_color.vert.h"

namespace {

using namespace pom::texture_test;
using namespace pom::harness;
using pom::machine::AttachmentBlend;
using pom::machine::FragmentMachine;
using pom::machine::FragmentState;

struct OpsCase {
  const char* name;
  uint32_t n, width, height, triangles, seed;
  Shader shader;
  std::vector<VkFormat> colors;
  VkFormat depth_stencil;
  FragmentState state;
};

constexpr uint32_t kFloatsPerVertex = 12;
const float kClearColor[4] = {0.2f, 0.4f, 0.6f, 0.8f};
const uint32_t kClearUint[4] = {0x5a5a1234u, 7u, 0u, 0u};

bool is_uint(VkFormat f) { return f == VK_FORMAT_R32_UINT; }
VkImageAspectFlags ds_aspects(VkFormat f) {
  VkImageAspectFlags a = 0;
  if (f == VK_FORMAT_D16_UNORM || f == VK_FORMAT_D32_SFLOAT || f == VK_FORMAT_D24_UNORM_S8_UINT ||
      f == VK_FORMAT_D32_SFLOAT_S8_UINT)
    a |= VK_IMAGE_ASPECT_DEPTH_BIT;
  if (f == VK_FORMAT_S8_UINT || f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D32_SFLOAT_S8_UINT)
    a |= VK_IMAGE_ASPECT_STENCIL_BIT;
  return a;
}

VkStencilOpState vk_stencil(const pom::machine::StencilFace& f) {
  return {f.fail_op, f.pass_op, f.depth_fail_op, f.compare_op, f.compare_mask, f.write_mask, f.reference};
}

// One aspect of one attachment, read back as vkCmdCopyImageToBuffer lays it out.
struct Readback {
  std::string what;
  std::vector<uint8_t> bytes;
  bool srgb = false;
};

// Native lavapipe: one render pass that clears (and, with `draw`, draws every triangle).
std::vector<Readback> native_render(GpuContext& ctx, const OpsCase& c, const std::vector<float>& vertices, bool draw) {
  std::vector<Image> targets;
  RenderPassBuilder builder;
  for (VkFormat f : c.colors) {
    targets.push_back(create_color_target(ctx, f, c.width, c.height));
    AttachmentDesc d;
    d.format = f;
    builder.color(d);
  }
  const bool has_ds = c.depth_stencil != VK_FORMAT_UNDEFINED;
  Image ds_target;
  if (has_ds) {
    ds_target = create_depth_target(ctx, c.depth_stencil, c.width, c.height);
    AttachmentDesc d;
    d.format = c.depth_stencil;
    d.stencil_load_op = VK_ATTACHMENT_LOAD_OP_CLEAR;
    d.stencil_store_op = VK_ATTACHMENT_STORE_OP_STORE;
    d.final_layout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    builder.depth(d);
  }
  VkRenderPass pass = builder.build(ctx);
  std::vector<VkImageView> views;
  for (const Image& t : targets) views.push_back(t.view);
  if (has_ds) views.push_back(ds_target.view);
  VkFramebuffer framebuffer = create_framebuffer(ctx, pass, views, c.width, c.height);

  const FragmentState& s = c.state;
  VkPipelineLayout layout = create_pipeline_layout(ctx, {});
  PipelineBuilder pb(layout, create_shader(ctx, varying_color_vert_spv), [&] {
    const std::vector<uint32_t> frag = fragment_shader_spirv(c.shader);
    return create_shader(ctx, frag.data(), frag.size() * 4);
  }());
  pb.vertex_binding(0, kFloatsPerVertex * sizeof(float))
      .vertex_attribute(0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0)
      .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 4 * sizeof(float))
      .vertex_attribute(2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 8 * sizeof(float))
      .viewport(c.width, c.height)
      .render_pass(pass)
      .blend_constants(s.blend_constants[0], s.blend_constants[1], s.blend_constants[2], s.blend_constants[3]);
  if (has_ds) pb.depth(s.depth_test, s.depth_write, s.depth_compare);
  if (s.stencil_test) pb.stencil(vk_stencil(s.front), vk_stencil(s.back));
  for (size_t a = 0; a < c.colors.size(); ++a) {
    const AttachmentBlend& b = s.attachments[a];
    VkPipelineColorBlendAttachmentState v{};
    v.blendEnable = b.enable;
    v.srcColorBlendFactor = b.src_color;
    v.dstColorBlendFactor = b.dst_color;
    v.colorBlendOp = b.color_op;
    v.srcAlphaBlendFactor = b.src_alpha;
    v.dstAlphaBlendFactor = b.dst_alpha;
    v.alphaBlendOp = b.alpha_op;
    v.colorWriteMask = b.write_mask;
    pb.blend(v);
  }
  pb.logic_op(s.logic_op_enable, s.logic_op);
  VkPipeline pipeline = draw ? pb.build(ctx) : VK_NULL_HANDLE;
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  // Readback buffer: every aspect 16-byte aligned.
  struct Copy {
    VkImage image;
    VkImageAspectFlags aspect;
    VkDeviceSize offset, size;
    std::string what;
    bool srgb;
  };
  std::vector<Copy> copies;
  VkDeviceSize total = 0;
  const VkDeviceSize pixels = VkDeviceSize(c.width) * c.height;
  const auto add = [&](VkImage image, VkImageAspectFlags aspect, VkDeviceSize texel, const std::string& what, bool srgb) {
    copies.push_back({image, aspect, total, pixels * texel, what, srgb});
    total += (pixels * texel + 15) & ~VkDeviceSize(15);
  };
  for (size_t a = 0; a < c.colors.size(); ++a) {
    const VkFormat f = c.colors[a];
    const uint32_t bytes = f == VK_FORMAT_R8_UNORM ? 1 : f == VK_FORMAT_R8G8_UNORM ? 2
                           : (f == VK_FORMAT_R16G16B16A16_SFLOAT || f == VK_FORMAT_R32G32_SFLOAT) ? 8
                           : f == VK_FORMAT_R32G32B32A32_SFLOAT ? 16 : 4;
    add(targets[a].image, VK_IMAGE_ASPECT_COLOR_BIT, bytes, "colour " + std::to_string(a),
        f == VK_FORMAT_R8G8B8A8_SRGB || f == VK_FORMAT_B8G8R8A8_SRGB);
  }
  if (ds_aspects(c.depth_stencil) & VK_IMAGE_ASPECT_DEPTH_BIT)
    add(ds_target.image, VK_IMAGE_ASPECT_DEPTH_BIT, c.depth_stencil == VK_FORMAT_D16_UNORM ? 2 : 4, "depth", false);
  if (ds_aspects(c.depth_stencil) & VK_IMAGE_ASPECT_STENCIL_BIT)
    add(ds_target.image, VK_IMAGE_ASPECT_STENCIL_BIT, 1, "stencil", false);
  Buffer readback = create_buffer(ctx, std::max<VkDeviceSize>(total, 16), VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    std::vector<VkClearValue> clears;
    for (VkFormat f : c.colors) {
      VkClearValue v{};
      if (is_uint(f)) std::memcpy(v.color.uint32, kClearUint, sizeof kClearUint);
      else std::memcpy(v.color.float32, kClearColor, sizeof kClearColor);
      clears.push_back(v);
    }
    if (has_ds) {
      VkClearValue v{};
      v.depthStencil = {0.5f, 0x5au};
      clears.push_back(v);
    }
    VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    info.renderPass = pass;
    info.framebuffer = framebuffer;
    info.renderArea = {{0, 0}, {c.width, c.height}};
    info.clearValueCount = static_cast<uint32_t>(clears.size());
    info.pClearValues = clears.data();
    vkCmdBeginRenderPass(cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
    if (draw) {
      const VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &offset);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
      vkCmdDraw(cmd, static_cast<uint32_t>(vertices.size() / kFloatsPerVertex), 1, 0, 0);
    }
    vkCmdEndRenderPass(cmd);
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_MEMORY_WRITE_BIT,
                            VK_ACCESS_TRANSFER_READ_BIT};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &barrier, 0,
                         nullptr, 0, nullptr);
    for (const Copy& copy : copies) {
      VkBufferImageCopy region{};
      region.bufferOffset = copy.offset;
      region.imageSubresource = {copy.aspect, 0, 0, 1};
      region.imageExtent = {c.width, c.height, 1};
      const VkImageLayout layout_now = copy.aspect == VK_IMAGE_ASPECT_COLOR_BIT
                                           ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL
                                           : VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
      vkCmdCopyImageToBuffer(cmd, copy.image, layout_now, readback.buffer, 1, &region);
    }
    VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER, nullptr, VK_ACCESS_TRANSFER_WRITE_BIT,
                            VK_ACCESS_HOST_READ_BIT};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0, nullptr,
                         0, nullptr);
  });
  std::vector<Readback> out;
  for (const Copy& copy : copies) {
    const uint8_t* at = static_cast<const uint8_t*>(readback.mapped) + copy.offset;
    out.push_back({copy.what, std::vector<uint8_t>(at, at + copy.size), copy.srgb});
  }
  return out;
}

void run_case(const OpsCase& c) {
  GpuContext ctx{ContextOptions{}};
  const pom::gpu::DeviceContext dc = device_context(ctx);
  TexCase tc{c.n, c.width, c.height, c.triangles, c.seed, c.shader, NativeState{}};
  const std::vector<float> vertices = scene_vertices(tc);
  FragmentMachine machine;
  ASSERT_EQ(machine.create(dc, machine_config(tc)), VK_SUCCESS);
  pom::machine::FramebufferFormats formats;
  formats.colors = c.colors;
  formats.depth_stencil = c.depth_stencil;
  ASSERT_EQ(machine.set_framebuffer(formats), VK_SUCCESS);

  // The cleared attachments, as the layer copies them in.
  const std::vector<Readback> cleared = native_render(ctx, c, vertices, false);
  std::vector<pom::machine::ImageSpan> spans;
  for (uint32_t a = 0; a < c.colors.size(); ++a) spans.push_back(machine.color_image(a));
  if (ds_aspects(c.depth_stencil) & VK_IMAGE_ASPECT_DEPTH_BIT) spans.push_back(machine.depth_image());
  if (ds_aspects(c.depth_stencil) & VK_IMAGE_ASPECT_STENCIL_BIT) spans.push_back(machine.stencil_image());
  ASSERT_EQ(spans.size(), cleared.size());
  for (size_t i = 0; i < spans.size(); ++i) {
    ASSERT_EQ(spans[i].size, cleared[i].bytes.size()) << cleared[i].what;
    std::memcpy(machine.image_data() + spans[i].offset, cleared[i].bytes.data(), cleared[i].bytes.size());
  }
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) { ASSERT_EQ(machine.record_load(cmd), VK_SUCCESS); });

  const pom::machine::TextureShader shader = make_shader(ctx, dc, machine, c.shader);
  ASSERT_NE(shader.pipeline, VK_NULL_HANDLE);
  pom::geometry::GeometryConfig geometry;
  pom::distribution::Distributor d(c.n, std::make_unique<pom::distribution::PomegranatePolicy>(geometry));
  run_geometry(vertices, shader.output, c.width, c.height, d);
  pom::machine::FragmentRunStats stats;
  ASSERT_EQ(machine.run(d, shader, c.state, &stats), VK_SUCCESS);
  EXPECT_EQ(machine.check_rings(), std::vector<std::string>{});
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) { ASSERT_EQ(machine.record_store(cmd), VK_SUCCESS); });

  const std::vector<Readback> native = native_render(ctx, c, vertices, true);
  for (size_t i = 0; i < spans.size(); ++i) {
    const uint8_t* ours = machine.image_data() + spans[i].offset;
    const std::vector<uint8_t>& want = native[i].bytes;
    uint32_t exact_diffs = 0, lsb_diffs = 0, changed = 0;
    const bool srgb_lsb = native[i].srgb && !pom::machine::host_rsqrt_table().valid;
    std::ostringstream report;
    const size_t texel = want.size() / (size_t(c.width) * c.height);
    for (size_t b = 0; b < want.size(); ++b) {
      changed += want[b] != cleared[i].bytes[b];
      if (want[b] == ours[b]) continue;
      if (srgb_lsb && b % 4 != 3 && (want[b] + 1 == ours[b] || ours[b] + 1 == want[b])) {
        ++lsb_diffs;
        continue;
      }
      if (++exact_diffs <= 6) {
        const size_t pixel = b / texel;
        report << "\n  " << native[i].what << " pixel (" << pixel % c.width << ", " << pixel / c.width << ") byte "
               << b % texel << ": native " << int(want[b]) << " ours " << int(ours[b]);
      }
    }
    EXPECT_EQ(exact_diffs, 0u) << native[i].what << " bytes differing from native lavapipe" << report.str();
    // NO_OP leaves every colour as cleared; everything else must change something.
    // Without the stencil test the stencil aspect keeps its clear value.
    const bool unchanged = (c.state.logic_op_enable && c.state.logic_op == VK_LOGIC_OP_NO_OP && i < c.colors.size()) ||
                           (native[i].what == "stencil" && !c.state.stencil_test);
    if (!unchanged) {
      EXPECT_GT(changed, 0u) << native[i].what << ": the draw should change the attachment";
    }
    if (lsb_diffs) std::cout << "[ ops ] " << native[i].what << ": " << lsb_diffs << " sRGB bytes 1 LSB off\n";
  }
}

class FragmentOps : public ::testing::TestWithParam<OpsCase> {};
TEST_P(FragmentOps, MatchesNativeLavapipe) { run_case(GetParam()); }

std::string case_name(const ::testing::TestParamInfo<OpsCase>& info) {
  return std::string(info.param.name) + "_n" + std::to_string(info.param.n);
}

// ---- Case builders -----------------------------------------------------------------------
FragmentState depth_less() {
  FragmentState s;
  s.depth_test = s.depth_write = true;
  s.depth_compare = VK_COMPARE_OP_LESS;
  return s;
}
FragmentState blended(VkBlendFactor sc, VkBlendFactor dc, VkBlendOp co, VkBlendFactor sa, VkBlendFactor da,
                      VkBlendOp ao) {
  FragmentState s = depth_less();
  for (AttachmentBlend& b : s.attachments) b = AttachmentBlend{true, sc, dc, co, sa, da, ao, 0xf};
  s.blend_constants[0] = 0.25f;
  s.blend_constants[1] = 0.7f;
  s.blend_constants[2] = 1.3f;  // clamped for UNORM targets
  s.blend_constants[3] = 0.45f;
  return s;
}
FragmentState blended(VkBlendFactor s, VkBlendFactor d, VkBlendOp op = VK_BLEND_OP_ADD) {
  return blended(s, d, op, s, d, op);
}
FragmentState logic(VkLogicOp op) {
  FragmentState s = depth_less();
  s.logic_op_enable = true;
  s.logic_op = op;
  return s;
}
FragmentState masked(VkColorComponentFlags mask, bool blend) {
  FragmentState s = blend ? blended(VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA) : depth_less();
  for (AttachmentBlend& b : s.attachments) b.write_mask = mask;
  return s;
}

constexpr VkFormat kRgba8 = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kD32 = VK_FORMAT_D32_SFLOAT;

OpsCase make(const char* name, uint32_t n, FragmentState s, std::vector<VkFormat> colors = {kRgba8},
             VkFormat ds = kD32, Shader shader = Shader::mrt) {
  return OpsCase{name, n, 67, 45, 90, 7 + n, shader, std::move(colors), ds, s};
}

std::vector<OpsCase> blend_cases() {
  using F = VkBlendFactor;
  std::vector<OpsCase> out;
  const struct {
    const char* name;
    F s, d;
  } factors[] = {
      {"one_zero", VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ZERO},
      {"one_one", VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE},
      {"srccolor_invsrccolor", VK_BLEND_FACTOR_SRC_COLOR, VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR},
      {"dstcolor_invdstcolor", VK_BLEND_FACTOR_DST_COLOR, VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR},
      {"dstalpha_invdstalpha", VK_BLEND_FACTOR_DST_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA},
      {"const_invconst", VK_BLEND_FACTOR_CONSTANT_COLOR, VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_COLOR},
      {"constalpha_invconstalpha", VK_BLEND_FACTOR_CONSTANT_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_ALPHA},
      {"saturate_one", VK_BLEND_FACTOR_SRC_ALPHA_SATURATE, VK_BLEND_FACTOR_ONE},
      {"srcalpha_srcalpha", VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_SRC_ALPHA},
  };
  for (const auto& f : factors) out.push_back(make(f.name, 4, blended(f.s, f.d)));
  const struct {
    const char* name;
    VkBlendOp op;
  } ops[] = {{"subtract", VK_BLEND_OP_SUBTRACT},
             {"revsubtract", VK_BLEND_OP_REVERSE_SUBTRACT},
             {"min", VK_BLEND_OP_MIN},
             {"max", VK_BLEND_OP_MAX}};
  for (const auto& o : ops)
    out.push_back(make(o.name, 4, blended(VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR, o.op)));
  out.push_back(make("separate_alpha", 16,
                     blended(VK_BLEND_FACTOR_SRC_COLOR, VK_BLEND_FACTOR_DST_ALPHA, VK_BLEND_OP_ADD,
                             VK_BLEND_FACTOR_ONE_MINUS_CONSTANT_ALPHA, VK_BLEND_FACTOR_SRC_ALPHA,
                             VK_BLEND_OP_REVERSE_SUBTRACT)));
  out.push_back(make("over_n1", 1, blended(VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA)));
  out.push_back(make("over_n64", 64, blended(VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA)));
  out.push_back(make("bgra_const", 16,
                     blended(VK_BLEND_FACTOR_CONSTANT_COLOR, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA, VK_BLEND_OP_ADD),
                     {VK_FORMAT_B8G8R8A8_UNORM}));
  out.push_back(make("mask_rb", 4, masked(VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_B_BIT, false)));
  out.push_back(make("mask_ga_blend", 16, masked(VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_A_BIT, true)));
  return out;
}

std::vector<OpsCase> logic_cases() {
  std::vector<OpsCase> out;
  static const char* const names[16] = {"clear", "and", "andrev", "copy", "andinv", "noop", "xor", "or",
                                        "nor", "equiv", "invert", "orrev", "copyinv", "orinv", "nand", "set"};
  for (uint32_t op = 0; op < 16; ++op) {
    static std::string labels[16];
    labels[op] = std::string("logic_") + names[op];
    out.push_back(make(labels[op].c_str(), op % 3 == 0 ? 1 : op % 3 == 1 ? 4 : 16, logic(VkLogicOp(op))));
  }
  return out;
}

// Each colour format opaque and blended (the float and sRGB ones blend in fp32).
std::vector<OpsCase> format_cases() {
  std::vector<OpsCase> out;
  const struct {
    const char* name;
    VkFormat format;
  } formats[] = {{"rgba8srgb", VK_FORMAT_R8G8B8A8_SRGB},  {"bgra8srgb", VK_FORMAT_B8G8R8A8_SRGB},
                 {"r8", VK_FORMAT_R8_UNORM},               {"rg8", VK_FORMAT_R8G8_UNORM},
                 {"rgba16f", VK_FORMAT_R16G16B16A16_SFLOAT}, {"r32f", VK_FORMAT_R32_SFLOAT},
                 {"rg32f", VK_FORMAT_R32G32_SFLOAT},       {"rgba32f", VK_FORMAT_R32G32B32A32_SFLOAT},
                 {"a2b10g10r10", VK_FORMAT_A2B10G10R10_UNORM_PACK32}};
  static std::vector<std::string> labels;
  labels.reserve(64);
  uint32_t k = 0;
  for (const auto& f : formats) {
    const bool srgb = f.format == VK_FORMAT_R8G8B8A8_SRGB || f.format == VK_FORMAT_B8G8R8A8_SRGB;
    labels.push_back(std::string(f.name) + "_opaque");
    OpsCase opaque = make(labels.back().c_str(), k % 3 == 0 ? 1 : k % 3 == 1 ? 4 : 16, depth_less(), {f.format});
    out.push_back(opaque);
    labels.push_back(std::string(f.name) + "_over");
    OpsCase over = make(labels.back().c_str(), k % 3 == 0 ? 4 : k % 3 == 1 ? 16 : 1,
                        blended(VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA), {f.format});
    out.push_back(over);
    if (srgb) {  // blending with destination-dependent factors is refused on sRGB (fragment_color.glsl)
      ++k;
      continue;
    }
    labels.push_back(std::string(f.name) + "_const_sub");
    OpsCase sub = make(labels.back().c_str(), 4,
                       blended(VK_BLEND_FACTOR_CONSTANT_COLOR, VK_BLEND_FACTOR_DST_COLOR, VK_BLEND_OP_SUBTRACT,
                               VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE, VK_BLEND_OP_ADD),
                       {f.format});
    out.push_back(sub);
    ++k;
  }
  FragmentState uint_logic = logic(VK_LOGIC_OP_XOR);
  out.push_back(make("r32ui_opaque", 4, depth_less(), {VK_FORMAT_R32_UINT}, kD32, Shader::uint_color));
  out.push_back(make("r32ui_xor", 16, uint_logic, {VK_FORMAT_R32_UINT}, kD32, Shader::uint_color));
  return out;
}

// Multiple render targets: independent blend per attachment, mixed formats.
std::vector<OpsCase> mrt_cases() {
  std::vector<OpsCase> out;
  FragmentState two = blended(VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA);
  two.attachments[1] = AttachmentBlend{true, VK_BLEND_FACTOR_ONE, VK_BLEND_FACTOR_ONE, VK_BLEND_OP_ADD,
                                       VK_BLEND_FACTOR_ZERO, VK_BLEND_FACTOR_ONE, VK_BLEND_OP_MAX, 0xb};
  out.push_back(make("mrt2", 4, two, {kRgba8, VK_FORMAT_B8G8R8A8_UNORM}));
  out.push_back(make("mrt2", 16, two, {kRgba8, VK_FORMAT_R16G16B16A16_SFLOAT}));
  FragmentState eight = depth_less();
  const VkBlendFactor factors[8] = {VK_BLEND_FACTOR_ONE,       VK_BLEND_FACTOR_SRC_ALPHA,      VK_BLEND_FACTOR_DST_COLOR,
                                    VK_BLEND_FACTOR_CONSTANT_COLOR, VK_BLEND_FACTOR_SRC_COLOR, VK_BLEND_FACTOR_ZERO,
                                    VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA, VK_BLEND_FACTOR_SRC_ALPHA_SATURATE};
  for (uint32_t a = 0; a < 8; ++a)
    eight.attachments[a] = AttachmentBlend{a != 0, factors[a], VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA, VkBlendOp(a % 5),
                                           factors[7 - a], VK_BLEND_FACTOR_ONE, VK_BLEND_OP_ADD, a == 5 ? 0x5u : 0xfu};
  eight.blend_constants[0] = 0.3f;
  eight.blend_constants[3] = 0.6f;
  const std::vector<VkFormat> eight_formats = {kRgba8,
                                               VK_FORMAT_B8G8R8A8_UNORM,
                                               VK_FORMAT_R8_UNORM,
                                               VK_FORMAT_R8G8_UNORM,
                                               VK_FORMAT_R16G16B16A16_SFLOAT,
                                               VK_FORMAT_R32_SFLOAT,
                                               VK_FORMAT_R32G32B32A32_SFLOAT,
                                               VK_FORMAT_A2B10G10R10_UNORM_PACK32};
  out.push_back(make("mrt8", 1, eight, eight_formats));
  out.push_back(make("mrt8", 16, eight, eight_formats));
  out.push_back(make("mrt8", 64, eight, eight_formats));
  return out;
}

// Depth formats and the stencil test: ops front and back, masks, reference.
std::vector<OpsCase> depth_stencil_cases() {
  std::vector<OpsCase> out;
  out.push_back(make("d16_less", 4, depth_less(), {kRgba8}, VK_FORMAT_D16_UNORM));
  FragmentState greater = depth_less();
  greater.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;
  out.push_back(make("d24s8_gequal", 16, greater, {kRgba8}, VK_FORMAT_D24_UNORM_S8_UINT));
  out.push_back(make("d32s8_less", 1, depth_less(), {kRgba8}, VK_FORMAT_D32_SFLOAT_S8_UINT));
  FragmentState stencil = depth_less();
  stencil.stencil_test = true;
  stencil.front = {VK_STENCIL_OP_INCREMENT_AND_WRAP, VK_STENCIL_OP_REPLACE, VK_STENCIL_OP_INVERT,
                   VK_COMPARE_OP_NOT_EQUAL, 0xf0, 0x3c, 0x91};
  stencil.back = {VK_STENCIL_OP_DECREMENT_AND_CLAMP, VK_STENCIL_OP_INCREMENT_AND_CLAMP, VK_STENCIL_OP_ZERO,
                  VK_COMPARE_OP_GREATER_OR_EQUAL, 0xff, 0xff, 0x40};
  out.push_back(make("stencil_d24s8", 4, stencil, {kRgba8}, VK_FORMAT_D24_UNORM_S8_UINT));
  out.push_back(make("stencil_d32s8", 16, stencil, {kRgba8}, VK_FORMAT_D32_SFLOAT_S8_UINT));
  FragmentState stencil_only = depth_less();
  stencil_only.stencil_test = true;
  stencil_only.front = {VK_STENCIL_OP_KEEP, VK_STENCIL_OP_INCREMENT_AND_WRAP, VK_STENCIL_OP_KEEP,
                        VK_COMPARE_OP_LESS_OR_EQUAL, 0xff, 0xff, 0x20};
  stencil_only.back = {VK_STENCIL_OP_REPLACE, VK_STENCIL_OP_DECREMENT_AND_WRAP, VK_STENCIL_OP_KEEP,
                       VK_COMPARE_OP_EQUAL, 0x0f, 0xf3, 0x5a};
  out.push_back(make("stencil_s8", 4, stencil_only, {kRgba8}, VK_FORMAT_S8_UINT));
  FragmentState stencil_blend = stencil;
  stencil_blend.attachments = blended(VK_BLEND_FACTOR_SRC_ALPHA, VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA).attachments;
  out.push_back(make("stencil_blend_d24s8", 64, stencil_blend, {kRgba8}, VK_FORMAT_D24_UNORM_S8_UINT));
  return out;
}

INSTANTIATE_TEST_SUITE_P(Formats, FragmentOps, ::testing::ValuesIn(format_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(Mrt, FragmentOps, ::testing::ValuesIn(mrt_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(DepthStencil, FragmentOps, ::testing::ValuesIn(depth_stencil_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(Blend, FragmentOps, ::testing::ValuesIn(blend_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(LogicOps, FragmentOps, ::testing::ValuesIn(logic_cases()), case_name);

}  // namespace
