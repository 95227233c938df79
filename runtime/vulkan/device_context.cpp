// The runtime's GPU objects (device_context.h).
#include "vulkan/device_context.h"

#include <bitset>
#include <cstring>

namespace pom::gpu {
namespace {

uint32_t find_memory_type(const VkPhysicalDeviceMemoryProperties& memory, uint32_t type_bits,
                          VkMemoryPropertyFlags wanted) {
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  return UINT32_MAX;
}

}  // namespace

VkResult create_host_buffer(const DeviceContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, HostBuffer* out) {
  *out = {};
  if (size == 0) size = 4;  // a buffer may not be empty
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkResult r = ctx.vk.CreateBuffer(ctx.device, &info, nullptr, &out->buffer);
  if (r != VK_SUCCESS) return r;
  VkMemoryRequirements req;
  ctx.vk.GetBufferMemoryRequirements(ctx.device, out->buffer, &req);
  const uint32_t type = find_memory_type(ctx.memory, req.memoryTypeBits,
                                         VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  if (type == UINT32_MAX) return VK_ERROR_OUT_OF_DEVICE_MEMORY;
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = type;
  r = ctx.vk.AllocateMemory(ctx.device, &alloc, nullptr, &out->memory);
  if (r != VK_SUCCESS) return r;
  r = ctx.vk.BindBufferMemory(ctx.device, out->buffer, out->memory, 0);
  if (r != VK_SUCCESS) return r;
  r = ctx.vk.MapMemory(ctx.device, out->memory, 0, VK_WHOLE_SIZE, 0, &out->mapped);
  if (r != VK_SUCCESS) return r;
  std::memset(out->mapped, 0, size);
  out->size = size;
  return VK_SUCCESS;
}

void destroy_host_buffer(const DeviceContext& ctx, HostBuffer* buffer) {
  if (buffer->buffer) ctx.vk.DestroyBuffer(ctx.device, buffer->buffer, nullptr);
  if (buffer->memory) ctx.vk.FreeMemory(ctx.device, buffer->memory, nullptr);  // unmaps
  *buffer = {};
}

VkResult ensure_host_buffer(const DeviceContext& ctx, VkDeviceSize bytes, VkBufferUsageFlags usage, HostBuffer* buffer) {
  if (buffer->buffer && buffer->size >= bytes) return VK_SUCCESS;
  const VkDeviceSize old_size = buffer->size;
  destroy_host_buffer(ctx, buffer);
  return create_host_buffer(ctx, bytes > 2 * old_size ? bytes : 2 * old_size, usage, buffer);
}

VkResult create_storage_set_layout(const DeviceContext& ctx, uint32_t count, VkDescriptorSetLayout* out,
                                   UniformMask uniform) {
  std::vector<VkDescriptorSetLayoutBinding> bindings(count);
  for (uint32_t b = 0; b < count; ++b)
    bindings[b] = {b, buffer_descriptor_type(uniform, b), 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = count;
  info.pBindings = bindings.data();
  return ctx.vk.CreateDescriptorSetLayout(ctx.device, &info, nullptr, out);
}

VkResult create_compute_pipeline(const DeviceContext& ctx, VkPipelineLayout layout, const uint32_t* code,
                                 size_t code_bytes, VkPipeline* out, const VkSpecializationInfo* spec) {
  VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  module_info.codeSize = code_bytes;
  module_info.pCode = code;
  VkShaderModule module = VK_NULL_HANDLE;
  VkResult r = ctx.vk.CreateShaderModule(ctx.device, &module_info, nullptr, &module);
  if (r != VK_SUCCESS) return r;
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  info.stage.pSpecializationInfo = spec;
  info.layout = layout;
  r = ctx.vk.CreateComputePipelines(ctx.device, VK_NULL_HANDLE, 1, &info, nullptr, out);
  ctx.vk.DestroyShaderModule(ctx.device, module, nullptr);
  return r;
}

VkResult create_storage_kernel(const DeviceContext& ctx, const uint32_t* code, size_t code_bytes,
                               uint32_t binding_count, uint32_t push_words, StorageKernel* out,
                               UniformMask uniform) {
  *out = {};
  out->binding_count = binding_count;
  out->push_words = push_words;
  out->uniform = uniform;
  VkResult r = create_storage_set_layout(ctx, binding_count, &out->set_layout, uniform);
  if (r != VK_SUCCESS) return r;
  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, 4 * push_words};
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &out->set_layout;
  layout_info.pushConstantRangeCount = push_words ? 1 : 0;
  layout_info.pPushConstantRanges = &range;
  r = ctx.vk.CreatePipelineLayout(ctx.device, &layout_info, nullptr, &out->layout);
  if (r != VK_SUCCESS) return r;
  if (code) {
    r = create_compute_pipeline(ctx, out->layout, code, code_bytes, &out->pipeline);
    if (r != VK_SUCCESS) return r;
  }
  const uint32_t uniform_count = static_cast<uint32_t>(std::bitset<32>(uniform).count());
  const uint32_t storage_count = binding_count - uniform_count;
  const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, storage_count ? storage_count : 1},
                                         {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniform_count ? uniform_count : 1}};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 2;
  pool_info.pPoolSizes = sizes;
  r = ctx.vk.CreateDescriptorPool(ctx.device, &pool_info, nullptr, &out->pool);
  if (r != VK_SUCCESS) return r;
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = out->pool;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &out->set_layout;
  return ctx.vk.AllocateDescriptorSets(ctx.device, &alloc, &out->set);
}

void write_storage_descriptors(const DeviceContext& ctx, VkDescriptorSet set, const std::vector<VkBuffer>& buffers,
                               UniformMask uniform) {
  std::vector<VkDescriptorBufferInfo> infos(buffers.size());
  std::vector<VkWriteDescriptorSet> writes(buffers.size());
  for (uint32_t b = 0; b < buffers.size(); ++b) {
    infos[b] = {buffers[b], 0, VK_WHOLE_SIZE};
    writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[b].dstSet = set;
    writes[b].dstBinding = b;
    writes[b].descriptorCount = 1;
    writes[b].descriptorType = buffer_descriptor_type(uniform, b);
    writes[b].pBufferInfo = &infos[b];
  }
  ctx.vk.UpdateDescriptorSets(ctx.device, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

void bind_storage_buffers(const DeviceContext& ctx, const StorageKernel& kernel, const std::vector<VkBuffer>& buffers) {
  write_storage_descriptors(ctx, kernel.set, buffers, kernel.uniform);
}

namespace {

void bind_kernel(const DeviceContext& ctx, VkCommandBuffer cmd, const StorageKernel& kernel, VkPipeline pipeline,
                 const uint32_t* push) {
  ctx.vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
  ctx.vk.CmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, kernel.layout, 0, 1, &kernel.set, 0, nullptr);
  if (kernel.push_words)
    ctx.vk.CmdPushConstants(cmd, kernel.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, 4 * kernel.push_words, push);
}

}  // namespace

void record_dispatch(const DeviceContext& ctx, VkCommandBuffer cmd, const StorageKernel& kernel, const uint32_t* push,
                     uint32_t groups_x, uint32_t groups_y, uint32_t groups_z) {
  record_dispatch(ctx, cmd, kernel, kernel.pipeline, push, groups_x, groups_y, groups_z);
}

void record_dispatch(const DeviceContext& ctx, VkCommandBuffer cmd, const StorageKernel& kernel, VkPipeline pipeline,
                     const uint32_t* push, uint32_t groups_x, uint32_t groups_y, uint32_t groups_z) {
  bind_kernel(ctx, cmd, kernel, pipeline, push);
  ctx.vk.CmdDispatch(cmd, groups_x, groups_y, groups_z);
}

void record_dispatch_indirect(const DeviceContext& ctx, VkCommandBuffer cmd, const StorageKernel& kernel,
                              VkPipeline pipeline, const uint32_t* push, VkBuffer args, VkDeviceSize offset) {
  bind_kernel(ctx, cmd, kernel, pipeline ? pipeline : kernel.pipeline, push);
  ctx.vk.CmdDispatchIndirect(cmd, args, offset);
}

void destroy_storage_kernel(const DeviceContext& ctx, StorageKernel* kernel) {
  if (kernel->pool) ctx.vk.DestroyDescriptorPool(ctx.device, kernel->pool, nullptr);
  if (kernel->pipeline) ctx.vk.DestroyPipeline(ctx.device, kernel->pipeline, nullptr);
  if (kernel->layout) ctx.vk.DestroyPipelineLayout(ctx.device, kernel->layout, nullptr);
  if (kernel->set_layout) ctx.vk.DestroyDescriptorSetLayout(ctx.device, kernel->set_layout, nullptr);
  *kernel = {};
}

void record_compute_barrier(const DeviceContext& ctx, VkCommandBuffer cmd) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_INDIRECT_COMMAND_READ_BIT;
  ctx.vk.CmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                            VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT, 0, 1, &barrier,
                            0, nullptr, 0, nullptr);
}

void record_host_barrier(const DeviceContext& ctx, VkCommandBuffer cmd) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT | VK_ACCESS_HOST_WRITE_BIT;
  ctx.vk.CmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                            VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

VkResult CommandRunner::create(const DeviceContext& ctx) {
  ctx_ = &ctx;
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = ctx.queue_family;
  VkResult r = ctx.vk.CreateCommandPool(ctx.device, &pool_info, nullptr, &pool_);
  if (r != VK_SUCCESS) return r;
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  r = ctx.vk.AllocateCommandBuffers(ctx.device, &alloc, &cmd_);
  if (r != VK_SUCCESS) return r;
  if (ctx.init_command_buffer) {
    r = ctx.init_command_buffer(cmd_);
    if (r != VK_SUCCESS) return r;
  }
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  return ctx.vk.CreateFence(ctx.device, &fence_info, nullptr, &fence_);
}

void CommandRunner::destroy() {
  if (!ctx_) return;
  if (fence_) ctx_->vk.DestroyFence(ctx_->device, fence_, nullptr);
  if (pool_) ctx_->vk.DestroyCommandPool(ctx_->device, pool_, nullptr);  // frees cmd_
  fence_ = VK_NULL_HANDLE;
  pool_ = VK_NULL_HANDLE;
  cmd_ = VK_NULL_HANDLE;
  ctx_ = nullptr;
}

VkResult CommandRunner::begin() {
  VkResult r = ctx_->vk.ResetCommandBuffer(cmd_, 0);
  if (r != VK_SUCCESS) return r;
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  return ctx_->vk.BeginCommandBuffer(cmd_, &info);
}

VkResult CommandRunner::submit_and_wait(uint32_t wait_count, const VkSemaphore* waits,
                                        const VkPipelineStageFlags* wait_stages, uint32_t signal_count,
                                        const VkSemaphore* signals) {
  VkResult r = ctx_->vk.EndCommandBuffer(cmd_);
  if (r != VK_SUCCESS) return r;
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.waitSemaphoreCount = wait_count;
  submit.pWaitSemaphores = waits;
  submit.pWaitDstStageMask = wait_stages;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd_;
  submit.signalSemaphoreCount = signal_count;
  submit.pSignalSemaphores = signals;
  r = ctx_->vk.QueueSubmit(ctx_->queue, 1, &submit, fence_);
  if (r != VK_SUCCESS) return r;
  r = ctx_->vk.WaitForFences(ctx_->device, 1, &fence_, VK_TRUE, UINT64_MAX);
  if (r != VK_SUCCESS) return r;
  return ctx_->vk.ResetFences(ctx_->device, 1, &fence_);
}

}  // namespace pom::gpu
