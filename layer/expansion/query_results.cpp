// QueryResultWriter (query_results.h): the driver reproduces the machine's query results.
#include "expansion/query_results.h"

#include <cassert>

#include "commands.gen.h"
#include "layer_state.h"
#include "query_samples.frag.h"
#include "query_samples.vert.h"

namespace pom::expansion {
namespace {

// The writer's framebuffers: powers of two, so that every row boundary is exact in
// normalized device coordinates; one draw covers at most side * side samples. lavapipe's
// render pass costs grow with the framebuffer's area (a 4096x4096 one ~2 ms on the 2-core
// machine, a 256x256 one ~0.1 ms), so a count takes the smaller where it holds it in one draw.
constexpr uint32_t kSides[QueryResultWriter::kFramebuffers] = {256, 4096};

float ndc(uint32_t pixels, uint32_t side) { return 2.0f * float(pixels) / float(side) - 1.0f; }

uint32_t framebuffer_for(uint64_t samples) {
  uint32_t i = 0;
  while (i + 1 < QueryResultWriter::kFramebuffers && uint64_t(kSides[i]) * kSides[i] < samples) ++i;
  return i;
}

VkResult create_module(DeviceState& device, const uint32_t* code, size_t bytes, VkShaderModule* out) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = bytes;
  info.pCode = code;
  return device.dispatch.CreateShaderModule(device.handle, &info, nullptr, out);
}

}  // namespace

VkResult QueryResultWriter::create(DeviceState& device) {
  VkSubpassDescription subpass{};  // no attachments: only the sample counter sees the draws
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  VkRenderPassCreateInfo pass_info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  pass_info.subpassCount = 1;
  pass_info.pSubpasses = &subpass;
  VkResult r = device.dispatch.CreateRenderPass(device.handle, &pass_info, nullptr, &render_pass_);
  if (r != VK_SUCCESS) return r;
  for (uint32_t i = 0; i < kFramebuffers; ++i) {
    VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fb.renderPass = render_pass_;
    fb.width = fb.height = kSides[i];
    fb.layers = 1;
    r = device.dispatch.CreateFramebuffer(device.handle, &fb, nullptr, &framebuffers_[i]);
    if (r != VK_SUCCESS) return r;
  }
  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, 4 * sizeof(float)};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.pushConstantRangeCount = 1;
  layout_info.pPushConstantRanges = &push;
  r = device.dispatch.CreatePipelineLayout(device.handle, &layout_info, nullptr, &layout_);
  if (r != VK_SUCCESS) return r;

  VkShaderModule vert = VK_NULL_HANDLE, frag = VK_NULL_HANDLE;
  r = create_module(device, query_samples_vert_spv, sizeof query_samples_vert_spv, &vert);
  if (r == VK_SUCCESS) r = create_module(device, query_samples_frag_spv, sizeof query_samples_frag_spv, &frag);
  if (r == VK_SUCCESS) {
    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT, vert,
                 "main", nullptr};
    stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT, frag,
                 "main", nullptr};
    VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    // Viewport and scissor are the chosen framebuffer's (dynamic).
    VkPipelineViewportStateCreateInfo viewports{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewports.viewportCount = 1;
    viewports.scissorCount = 1;
    const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamic_states;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewports;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout_;
    info.renderPass = render_pass_;
    r = device.dispatch.CreateGraphicsPipelines(device.handle, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_);
  }
  if (vert) device.dispatch.DestroyShaderModule(device.handle, vert, nullptr);
  if (frag) device.dispatch.DestroyShaderModule(device.handle, frag, nullptr);
  return r;
}

void QueryResultWriter::destroy(DeviceState& device) {
  if (pipeline_) device.dispatch.DestroyPipeline(device.handle, pipeline_, nullptr);
  if (layout_) device.dispatch.DestroyPipelineLayout(device.handle, layout_, nullptr);
  for (VkFramebuffer fb : framebuffers_)
    if (fb) device.dispatch.DestroyFramebuffer(device.handle, fb, nullptr);
  if (render_pass_) device.dispatch.DestroyRenderPass(device.handle, render_pass_, nullptr);
  *this = QueryResultWriter{};
}

// Exactly `samples` samples: whole screens, then whole rows, then the rest of one row.
void QueryResultWriter::record_samples(DeviceState& device, VkCommandBuffer cmd, uint64_t samples) const {
  const CommandDispatch& vk = device.dispatch.commands;
  const uint32_t fb = framebuffer_for(samples);
  const uint32_t side = kSides[fb];
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = render_pass_;
  begin.framebuffer = framebuffers_[fb];
  begin.renderArea = {{0, 0}, {side, side}};
  vk.CmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  const VkViewport viewport{0, 0, float(side), float(side), 0, 1};
  vk.CmdSetViewport(cmd, 0, 1, &viewport);
  vk.CmdSetScissor(cmd, 0, 1, &begin.renderArea);
  auto rectangle = [&](uint32_t x1, uint32_t y0, uint32_t y1) {
    const float ndc_rect[4] = {ndc(0, side), ndc(y0, side), ndc(x1, side), ndc(y1, side)};
    vk.CmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof ndc_rect, ndc_rect);
    vk.CmdDraw(cmd, 6, 1, 0, 0);
  };
  const uint64_t screen = uint64_t(side) * side;
  for (; samples >= screen; samples -= screen) rectangle(side, 0, side);
  const uint32_t rows = static_cast<uint32_t>(samples / side);
  const uint32_t rest = static_cast<uint32_t>(samples % side);
  if (rows) rectangle(side, 0, rows);
  if (rest) rectangle(rest, rows, rows + 1);
  vk.CmdEndRenderPass(cmd);
}

VkResult QueryResultWriter::record(DeviceState& device, VkCommandBuffer cmd, const std::vector<QueryAction>& actions) {
  if (actions.empty()) return VK_SUCCESS;
  if (!pipeline_) {
    VkResult r = create(device);
    if (r != VK_SUCCESS) {
      destroy(device);
      return r;
    }
  }
  const CommandDispatch& vk = device.dispatch.commands;
  for (const QueryAction& a : actions) {
    switch (a.command->type) {
      case CmdType::CmdEndQuery: {
        const auto& end = static_cast<const CmdEndQuery&>(*a.command);
        vk.CmdBeginQuery(cmd, end.queryPool, end.query, a.flags);
        if (a.samples) record_samples(device, cmd, a.samples);
        vk.CmdEndQuery(cmd, end.queryPool, end.query);
        break;
      }
      case CmdType::CmdWriteTimestamp: {
        const auto& t = static_cast<const CmdWriteTimestamp&>(*a.command);
        vk.CmdWriteTimestamp(cmd, t.pipelineStage, t.queryPool, t.query);
        break;
      }
      case CmdType::CmdWriteTimestamp2: {
        const auto& t = static_cast<const CmdWriteTimestamp2&>(*a.command);
        vk.CmdWriteTimestamp2(cmd, t.stage, t.queryPool, t.query);
        break;
      }
      default: assert(!"QueryAction of a command other than vkCmdEndQuery / vkCmdWriteTimestamp(2)"); break;
    }
  }
  return VK_SUCCESS;
}

}  // namespace pom::expansion
