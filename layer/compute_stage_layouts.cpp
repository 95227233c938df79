// Adding the COMPUTE stage to the application's layouts (see compute_stage_layouts.h).
#include "compute_stage_layouts.h"

#include <algorithm>
#include <mutex>
#include <shared_mutex>
#include <vector>

#include "common/log.h"

#include "capture/replay.h"
#include "entry_points.h"
#include "layer_state.h"
#include "tracking/pipeline_copy.h"

namespace pom {

VkShaderStageFlags with_compute_stage(VkShaderStageFlags stages) {
  constexpr VkShaderStageFlags kTranslated = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  return (stages & kTranslated) ? (stages | VK_SHADER_STAGE_COMPUTE_BIT) : stages;
}

namespace {

VKAPI_ATTR VkResult VKAPI_CALL CreateDescriptorSetLayout(VkDevice device, const VkDescriptorSetLayoutCreateInfo* info,
                                                         const VkAllocationCallbacks* allocator,
                                                         VkDescriptorSetLayout* layout) {
  DeviceState* state = find_device(dispatch_key(device));
  std::vector<VkDescriptorSetLayoutBinding> bindings(info->pBindings, info->pBindings + info->bindingCount);
  for (VkDescriptorSetLayoutBinding& b : bindings) b.stageFlags = with_compute_stage(b.stageFlags);
  VkDescriptorSetLayoutCreateInfo patched = *info;
  patched.pBindings = bindings.data();
  VkResult r = state->dispatch.CreateDescriptorSetLayout(device, &patched, allocator, layout);
  if (r == VK_SUCCESS) state->objects.descriptor_set_layouts.insert(*layout, copy_descriptor_set_layout(*info));
  return r;
}

VKAPI_ATTR VkResult VKAPI_CALL CreatePipelineLayout(VkDevice device, const VkPipelineLayoutCreateInfo* info,
                                                    const VkAllocationCallbacks* allocator, VkPipelineLayout* layout) {
  DeviceState* state = find_device(dispatch_key(device));
  std::vector<VkPushConstantRange> ranges(info->pPushConstantRanges,
                                          info->pPushConstantRanges + info->pushConstantRangeCount);
  bool has_compute = false;
  uint32_t begin = UINT32_MAX, end = 0;
  for (const VkPushConstantRange& r : ranges) {
    has_compute |= (r.stageFlags & VK_SHADER_STAGE_COMPUTE_BIT) != 0;
    if (with_compute_stage(r.stageFlags) != r.stageFlags) {
      begin = std::min(begin, r.offset);
      end = std::max(end, r.offset + r.size);
    }
  }
  const bool add_range = !has_compute && begin < end;
  if (has_compute && begin < end) {
    log_once(LogLevel::info, "compute-push-range",
             "a pipeline layout has both graphics and compute push constants; the layer keeps it as it is");
  }
  if (add_range) ranges.push_back({VK_SHADER_STAGE_COMPUTE_BIT, begin, end - begin});
  VkPipelineLayoutCreateInfo patched = *info;
  patched.pushConstantRangeCount = static_cast<uint32_t>(ranges.size());
  patched.pPushConstantRanges = ranges.data();
  VkResult r = state->dispatch.CreatePipelineLayout(device, &patched, allocator, layout);
  if (r == VK_SUCCESS) state->objects.pipeline_layouts.insert(*layout, copy_pipeline_layout(state->objects, *info));
  if (r == VK_SUCCESS && add_range) {
    std::unique_lock<std::shared_mutex> lock(state->layout_mutex);
    state->compute_push_layouts.insert(*layout);
  }
  return r;
}

VKAPI_ATTR void VKAPI_CALL DestroyPipelineLayout(VkDevice device, VkPipelineLayout layout,
                                                 const VkAllocationCallbacks* allocator) {
  DeviceState* state = find_device(dispatch_key(device));
  {
    std::unique_lock<std::shared_mutex> lock(state->layout_mutex);
    state->compute_push_layouts.erase(layout);  // the handle value may be reused
  }
  state->objects.pipeline_layouts.erase(layout);
  state->dispatch.DestroyPipelineLayout(device, layout, allocator);
}

}  // namespace

void replay_CmdPushConstants(const CmdPushConstants& cmd, ReplayContext& ctx) {
  VkShaderStageFlags stages = cmd.stageFlags;
  if (pomegranate_mode()) {
    DeviceState& device = ctx.device();
    std::shared_lock<std::shared_mutex> lock(device.layout_mutex);
    if (device.compute_push_layouts.count(cmd.layout)) stages |= VK_SHADER_STAGE_COMPUTE_BIT;
  }
  ctx.dispatch().CmdPushConstants(ctx.target(), cmd.layout, stages, cmd.offset, cmd.size, cmd.pValues);
}

PFN_vkCreateDescriptorSetLayout const layer_CreateDescriptorSetLayout = &CreateDescriptorSetLayout;
PFN_vkCreatePipelineLayout const layer_CreatePipelineLayout = &CreatePipelineLayout;
PFN_vkDestroyPipelineLayout const layer_DestroyPipelineLayout = &DestroyPipelineLayout;

}  // namespace pom
