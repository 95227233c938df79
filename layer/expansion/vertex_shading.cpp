// Vertex shading of one draw (vertex_shading.h).
#include "expansion/vertex_shading.h"

#include <algorithm>
#include <cstring>

#include "common/log.h"

namespace pom::expansion {
namespace {

constexpr uint32_t kFixedBindings = 3;  // draw parameters, indices, output

uint32_t index_size(VkIndexType type) {
  switch (type) {
    case VK_INDEX_TYPE_UINT32: return 4;
    case VK_INDEX_TYPE_UINT8_EXT: return 1;
    default: return 2;
  }
}

}  // namespace

VkResult VertexStage::create(const gpu::DeviceContext& ctx, const std::vector<uint32_t>& spirv,
                             const std::vector<VkDescriptorSetLayout>& app_set_layouts, uint32_t app_push_bytes,
                             const shader::VertexInputState& input, const records::VertexLayout& layout) {
  ctx_ = &ctx;
  layout_ = layout;
  for (const VkVertexInputBindingDescription& b : input.bindings) binding_slots_ = std::max(binding_slots_, b.binding + 1);
  const uint32_t binding_count = kFixedBindings + binding_slots_;
  VkResult r = gpu::create_storage_set_layout(ctx, binding_count, &layer_layout_);
  if (r != VK_SUCCESS) return r;
  return create_compute_stage(ctx, app_set_layouts, app_push_bytes, layer_layout_, spirv, &stage_);
}

void VertexStage::destroy() {
  if (!ctx_) return;
  own_.destroy();
  destroy_compute_stage(*ctx_, &stage_);
  if (layer_layout_) ctx_->vk.DestroyDescriptorSetLayout(ctx_->device, layer_layout_, nullptr);
  layer_layout_ = VK_NULL_HANDLE;
  ctx_ = nullptr;
}

void ShadedVertices::destroy() {
  if (!ctx_) return;
  if (pool_) ctx_->vk.DestroyDescriptorPool(ctx_->device, pool_, nullptr);
  gpu::destroy_host_buffer(*ctx_, &params_);
  gpu::destroy_host_buffer(*ctx_, &output_);
  gpu::destroy_host_buffer(*ctx_, &indices_);
  pool_ = VK_NULL_HANDLE;
  pool_bindings_ = 0;
  ctx_ = nullptr;
}

VkResult VertexStage::record(VkCommandBuffer cmd, const VertexDraw& draw, ShadedVertices* out) {
  const gpu::DeviceContext& ctx = *ctx_;
  const uint64_t invocations = uint64_t(draw.count) * draw.instance_count;
  if (invocations == 0) return VK_SUCCESS;
  if (invocations > (1u << 26)) {
    POM_LOG_ERROR("a draw of %llu vertex invocations is beyond what the layer shades at once",
                  static_cast<unsigned long long>(invocations));
    return VK_ERROR_OUT_OF_HOST_MEMORY;
  }
  out->ctx_ = &ctx;
  const uint32_t binding_count = kFixedBindings + binding_slots_;
  VkResult r = VK_SUCCESS;
  if (out->pool_bindings_ < binding_count) {
    if (out->pool_) ctx.vk.DestroyDescriptorPool(ctx.device, out->pool_, nullptr);
    out->pool_ = VK_NULL_HANDLE;
    out->pool_bindings_ = 0;
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, binding_count};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = 1;
    pool_info.pPoolSizes = &size;
    r = ctx.vk.CreateDescriptorPool(ctx.device, &pool_info, nullptr, &out->pool_);
    if (r != VK_SUCCESS) return r;
    out->pool_bindings_ = binding_count;
  }
  if (!out->params_.buffer)
    r = gpu::create_host_buffer(ctx, sizeof(shader::VertexDrawParams), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, &out->params_);
  if (r != VK_SUCCESS) return r;
  r = gpu::ensure_host_buffer(ctx, 4ull * invocations * layout_.stride(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                              &out->output_);
  if (r != VK_SUCCESS) return r;
  const uint32_t isize = index_size(draw.index_type);
  const uint64_t index_bytes = uint64_t(isize) * draw.count;
  if (draw.indexed) {
    // Whole words: the wrapper reads indices as uints.
    r = gpu::ensure_host_buffer(ctx, (index_bytes + 3) & ~uint64_t(3),
                                VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, &out->indices_);
    if (r != VK_SUCCESS) return r;
  }

  shader::VertexDrawParams params;
  params.vertex_count = draw.count;
  params.instance_count = draw.instance_count;
  params.first_vertex = draw.indexed ? 0 : draw.first;
  params.vertex_offset = draw.indexed ? draw.vertex_offset : 0;
  params.first_instance = draw.first_instance;
  params.draw_index = draw.draw_index;
  params.index_size = draw.indexed ? isize : 0;
  params.index_byte_offset = 0;  // the wrapper reads the draw's index range copied to indices_
  params.primitive_restart = draw.primitive_restart ? 1 : 0;
  params.output_word_offset = 0;
  for (uint32_t b = 0; b < binding_slots_ && b < draw.vertex_buffers.size(); ++b) {
    params.binding_byte_offset[b] = static_cast<uint32_t>(draw.vertex_buffers[b].offset);
    params.binding_stride[b] = draw.vertex_buffers[b].stride;
  }
  std::memcpy(out->params_.mapped, &params, sizeof(params));

  r = ctx.vk.ResetDescriptorPool(ctx.device, out->pool_, 0);
  if (r != VK_SUCCESS) return r;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = out->pool_;
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &layer_layout_;
  r = ctx.vk.AllocateDescriptorSets(ctx.device, &alloc, &set);
  if (r != VK_SUCCESS) return r;
  // Unused slots (non-indexed draws, binding numbers the pipeline skips) get the params
  // buffer: every binding needs a valid descriptor.
  std::vector<VkBuffer> buffers(binding_count, out->params_.buffer);
  if (draw.indexed) buffers[1] = out->indices_.buffer;
  buffers[2] = out->output_.buffer;
  for (uint32_t b = 0; b < binding_slots_; ++b)
    if (b < draw.vertex_buffers.size() && draw.vertex_buffers[b].buffer)
      buffers[kFixedBindings + b] = draw.vertex_buffers[b].buffer;
  gpu::write_storage_descriptors(ctx, set, buffers);

  if (draw.indexed) {
    // The draw's index range into the layer's buffer, for the wrapper and the geometry
    // stage: reading the application's buffer as words would run past its end when its
    // size is not a multiple of 4 (the last index would read as 0).
    VkBufferCopy copy{draw.index_offset + uint64_t(draw.first) * isize, 0, index_bytes};
    ctx.vk.CmdCopyBuffer(cmd, draw.index_buffer, out->indices_.buffer, 1, &copy);
    gpu::record_compute_barrier(ctx, cmd);
  }
  record_bind_stage(ctx, cmd, stage_, draw.app, set);
  const uint32_t groups = static_cast<uint32_t>((invocations + shader::kVertexWrapperLocalSize - 1) /
                                                shader::kVertexWrapperLocalSize);
  ctx.vk.CmdDispatch(cmd, groups, 1, 1);
  return VK_SUCCESS;
}

VkResult VertexStage::shade(gpu::CommandRunner& runner, const VertexDraw& draw) {
  if (uint64_t(draw.count) * draw.instance_count == 0) return VK_SUCCESS;
  VkResult r = runner.begin();
  if (r != VK_SUCCESS) return r;
  r = record(runner.cmd(), draw, &own_);
  if (r != VK_SUCCESS) return r;  // the runner's next begin() resets the command buffer
  gpu::record_host_barrier(*ctx_, runner.cmd());
  return runner.submit_and_wait();
}

}  // namespace pom::expansion
