// Compute helpers (see compute.h).
#include "compute.h"

#include "check.h"
#include "pipeline.h"
#include "resources.h"

namespace pom::harness {

VkPipeline create_compute_pipeline(GpuContext& ctx, VkPipelineLayout layout, VkShaderModule module,
                                   const std::vector<uint32_t>& specialization) {
  std::vector<VkSpecializationMapEntry> entries;
  for (uint32_t i = 0; i < specialization.size(); ++i) entries.push_back({i, 4 * i, 4});
  const VkSpecializationInfo spec{uint32_t(entries.size()), entries.data(), 4 * specialization.size(),
                                  specialization.data()};
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT,
                module, "main", specialization.empty() ? nullptr : &spec};
  info.layout = layout;
  VkPipeline pipeline;
  POM_CHECK_VK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  ctx.defer_destroy([&ctx, pipeline] { vkDestroyPipeline(ctx.device(), pipeline, nullptr); });
  return pipeline;
}

void StorageKernel::record(VkCommandBuffer cmd, uint32_t groups) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
  if (!push.empty())
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, uint32_t(push.size() * 4), push.data());
  vkCmdDispatch(cmd, groups, 1, 1);
}

StorageKernel create_storage_kernel(GpuContext& ctx, VkDescriptorPool pool, const uint32_t* code, size_t code_bytes,
                                    const std::vector<VkBuffer>& buffers, std::vector<uint32_t> push,
                                    const std::vector<uint32_t>& specialization, uint32_t uniform) {
  const auto type = [uniform](uint32_t b) {
    return (uniform >> b) & 1u ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  };
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  for (uint32_t b = 0; b < buffers.size(); ++b) bindings.push_back({b, type(b), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  VkDescriptorSetLayout set_layout = create_set_layout(ctx, bindings);
  std::vector<VkPushConstantRange> ranges;
  if (!push.empty()) ranges.push_back({VK_SHADER_STAGE_COMPUTE_BIT, 0, uint32_t(push.size() * sizeof(uint32_t))});
  StorageKernel k;
  k.layout = create_pipeline_layout(ctx, {set_layout}, ranges);
  k.pipeline = create_compute_pipeline(ctx, k.layout, create_shader(ctx, code, code_bytes), specialization);
  k.set = allocate_descriptor_set(ctx, pool, set_layout);
  for (uint32_t b = 0; b < buffers.size(); ++b)
    write_buffer_descriptor(ctx, k.set, b, type(b), buffers[b], 0, VK_WHOLE_SIZE);
  k.push = std::move(push);
  return k;
}

}  // namespace pom::harness
