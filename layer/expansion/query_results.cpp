// QueryResultWriter (query_results.h): the driver reproduces the machine's query results.
#include "expansion/query_results.h"

#include <cassert>

#include "commands.gen.h"
#include "layer_state.h"
#include "query_samples.frag.h"
#include "query_samples.vert.h"

namespace pom::expansion {
namespace {

// The writer's framebuffer: a power of two, so that every row boundary is exact in
// normalized device coordinates; one draw covers at most kSide * kSide samples.
constexpr uint32_t kSide = 4096;

float ndc(uint32_t pixels) { return 2.0f * float(pixels) / float(kSide) - 1.0f; }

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
  VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb.renderPass = render_pass_;
  fb.width = fb.height = kSide;
  fb.layers = 1;
  r = device.dispatch.CreateFramebuffer(device.handle, &fb, nullptr, &framebuffer_);
  if (r != VK_SUCCESS) return r;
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
    const VkViewport viewport{0, 0, float(kSide), float(kSide), 0, 1};
    const VkRect2D scissor{{0, 0}, {kSide, kSide}};
    VkPipelineViewportStateCreateInfo viewports{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewports.viewportCount = 1;
    viewports.pViewports = &viewport;
    viewports.scissorCount = 1;
    viewports.pScissors = &scissor;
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
  if (framebuffer_) device.dispatch.DestroyFramebuffer(device.handle, framebuffer_, nullptr);
  if (render_pass_) device.dispatch.DestroyRenderPass(device.handle, render_pass_, nullptr);
  *this = QueryResultWriter{};
}

// Exactly `samples` samples: whole screens, then whole rows, then the rest of one row.
void QueryResultWriter::record_samples(DeviceState& device, VkCommandBuffer cmd, uint64_t samples) const {
  const CommandDispatch& vk = device.dispatch.commands;
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = render_pass_;
  begin.framebuffer = framebuffer_;
  begin.renderArea = {{0, 0}, {kSide, kSide}};
  vk.CmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  auto rectangle = [&](uint32_t x1, uint32_t y0, uint32_t y1) {
    const float ndc_rect[4] = {ndc(0), ndc(y0), ndc(x1), ndc(y1)};
    vk.CmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof ndc_rect, ndc_rect);
    vk.CmdDraw(cmd, 6, 1, 0, 0);
  };
  constexpr uint64_t kScreen = uint64_t(kSide) * kSide;
  for (; samples >= kScreen; samples -= kScreen) rectangle(kSide, 0, kSide);
  const uint32_t rows = static_cast<uint32_t>(samples / kSide);
  const uint32_t rest = static_cast<uint32_t>(samples % kSide);
  if (rows) rectangle(kSide, 0, rows);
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
