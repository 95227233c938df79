// Translated stages as compute pipelines over the app's resources (compute_stage.h).
#include "expansion/compute_stage.h"

#include <algorithm>

namespace pom::expansion {

VkResult create_compute_stage(const gpu::DeviceContext& ctx, const std::vector<VkDescriptorSetLayout>& app_set_layouts,
                              uint32_t app_push_bytes, VkDescriptorSetLayout layer_set_layout,
                              const std::vector<uint32_t>& spirv, ComputeStage* out) {
  *out = {};
  std::vector<VkDescriptorSetLayout> set_layouts = app_set_layouts;
  set_layouts.push_back(layer_set_layout);
  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, app_push_bytes};
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = static_cast<uint32_t>(set_layouts.size());
  info.pSetLayouts = set_layouts.data();
  info.pushConstantRangeCount = app_push_bytes ? 1 : 0;
  info.pPushConstantRanges = &range;
  VkResult r = ctx.vk.CreatePipelineLayout(ctx.device, &info, nullptr, &out->layout);
  if (r != VK_SUCCESS) return r;
  out->layer_set = static_cast<uint32_t>(app_set_layouts.size());
  out->push_bytes = app_push_bytes;
  return gpu::create_compute_pipeline(ctx, out->layout, spirv.data(), spirv.size() * 4, &out->pipeline);
}

void destroy_compute_stage(const gpu::DeviceContext& ctx, ComputeStage* stage) {
  if (stage->pipeline) ctx.vk.DestroyPipeline(ctx.device, stage->pipeline, nullptr);
  if (stage->layout) ctx.vk.DestroyPipelineLayout(ctx.device, stage->layout, nullptr);
  *stage = {};
}

bool operator==(const AppResources& a, const AppResources& b) {
  if (a.sets.size() != b.sets.size() || a.push_descriptors != b.push_descriptors || a.push_constants != b.push_constants)
    return false;
  for (size_t i = 0; i < a.sets.size(); ++i)
    if (a.sets[i].set != b.sets[i].set || a.sets[i].handle != b.sets[i].handle ||
        a.sets[i].dynamic_offsets != b.sets[i].dynamic_offsets)
      return false;
  return true;
}

void record_bind_app_resources(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const ComputeStage& stage,
                               const AppResources& app) {
  for (const AppDescriptorSet& s : app.sets) {
    if (s.set >= stage.layer_set || !s.handle) continue;
    ctx.vk.CmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, stage.layout, s.set, 1, &s.handle,
                                 static_cast<uint32_t>(s.dynamic_offsets.size()), s.dynamic_offsets.data());
  }
  for (const CmdPushDescriptorSetKHR* push : app.push_descriptors) {
    if (push->set >= stage.layer_set || !ctx.vk.CmdPushDescriptorSetKHR) continue;
    ctx.vk.CmdPushDescriptorSetKHR(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, stage.layout, push->set,
                                   push->descriptorWriteCount, push->pDescriptorWrites);
  }
  const uint32_t bytes = std::min<uint32_t>(stage.push_bytes, static_cast<uint32_t>(app.push_constants.size()));
  if (bytes) ctx.vk.CmdPushConstants(cmd, stage.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, bytes, app.push_constants.data());
}

void record_bind_stage(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const ComputeStage& stage,
                       const AppResources& app, VkDescriptorSet layer_descriptor_set) {
  ctx.vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, stage.pipeline);
  record_bind_app_resources(ctx, cmd, stage, app);
  ctx.vk.CmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, stage.layout, stage.layer_set, 1,
                               &layer_descriptor_set, 0, nullptr);
}

}  // namespace pom::expansion
