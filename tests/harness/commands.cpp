// Command-buffer helpers and image read-back. Read-back commands go through the same
// context as the scene (so through the layer on the layered run): copying out of the
// attachments is part of what the comparison tests.
#include "commands.h"

#include "check.h"

#include <chrono>
#include <cstring>
#include <utility>
#include <vector>

namespace pom::harness {

namespace {
uint32_t g_steady_repeats = 0;  // set_steady_state_repeats: benchmark processes only
std::vector<std::vector<double>> g_resubmit_times_ms;
}  // namespace

void set_steady_state_repeats(uint32_t repeats) { g_steady_repeats = repeats; }

std::vector<std::vector<double>> take_resubmit_times_ms() { return std::exchange(g_resubmit_times_ms, {}); }

VkCommandBuffer allocate_command_buffer(GpuContext& ctx, VkCommandBufferLevel level) {
  VkCommandBufferAllocateInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  info.commandPool = ctx.command_pool();
  info.level = level;
  info.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  POM_CHECK_VK(vkAllocateCommandBuffers(ctx.device(), &info, &cmd));
  return cmd;
}

void begin_command_buffer(VkCommandBuffer cmd, VkCommandBufferUsageFlags flags) {
  VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  // Resubmitted buffers must not be one-time-submit (the layer invalidates those, as Vulkan says).
  info.flags = g_steady_repeats ? (flags & ~VkCommandBufferUsageFlags(VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT)) : flags;
  POM_CHECK_VK(vkBeginCommandBuffer(cmd, &info));
}

void end_command_buffer(VkCommandBuffer cmd) { POM_CHECK_VK(vkEndCommandBuffer(cmd)); }

void submit_and_wait(GpuContext& ctx, VkCommandBuffer cmd) {
  VkDevice device = ctx.device();
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateFence(device, &fence_info, nullptr, &fence));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  VkResult result = vkQueueSubmit(ctx.queue(), 1, &submit, fence);
  if (result == VK_SUCCESS) result = vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX);
  std::vector<double> repeat_ms;
  for (uint32_t i = 0; i < g_steady_repeats && result == VK_SUCCESS; ++i) {
    result = vkResetFences(device, 1, &fence);
    const auto start = std::chrono::steady_clock::now();
    if (result == VK_SUCCESS) result = vkQueueSubmit(ctx.queue(), 1, &submit, fence);
    if (result == VK_SUCCESS) result = vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX);
    repeat_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  vkDestroyFence(device, fence, nullptr);
  POM_CHECK_VK(result);
  if (!repeat_ms.empty()) g_resubmit_times_ms.push_back(std::move(repeat_ms));
}

void submit_one_shot(GpuContext& ctx, const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBuffer cmd = allocate_command_buffer(ctx);
  try {
    begin_command_buffer(cmd);
    record(cmd);
    end_command_buffer(cmd);
    submit_and_wait(ctx, cmd);
  } catch (...) {
    vkDeviceWaitIdle(ctx.device());  // the buffer may be pending if only the wait failed
    vkFreeCommandBuffers(ctx.device(), ctx.command_pool(), 1, &cmd);
    throw;
  }
  vkFreeCommandBuffers(ctx.device(), ctx.command_pool(), 1, &cmd);
}

void transition_image(VkCommandBuffer cmd, const Image& image, const LayoutTransition& t) {
  VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.srcAccessMask = t.src_access;
  barrier.dstAccessMask = t.dst_access;
  barrier.oldLayout = t.old_layout;
  barrier.newLayout = t.new_layout;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image.image;
  barrier.subresourceRange = {image.aspect, t.base_mip, t.mip_count, 0, image.layers};
  vkCmdPipelineBarrier(cmd, t.src_stage, t.dst_stage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

void transition_image2(VkCommandBuffer cmd, const Image& image, const LayoutTransition2& t) {
  VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  barrier.srcStageMask = t.src_stage;
  barrier.srcAccessMask = t.src_access;
  barrier.dstStageMask = t.dst_stage;
  barrier.dstAccessMask = t.dst_access;
  barrier.oldLayout = t.old_layout;
  barrier.newLayout = t.new_layout;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image.image;
  barrier.subresourceRange = {image.aspect, 0, VK_REMAINING_MIP_LEVELS, 0, 1};
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 1;
  dependency.pImageMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dependency);
}

VkRenderingAttachmentInfo rendering_attachment(const Image& image, VkImageLayout layout, VkAttachmentLoadOp load_op,
                                               VkClearValue clear) {
  VkRenderingAttachmentInfo info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  info.imageView = image.view;
  info.imageLayout = layout;
  info.loadOp = load_op;
  info.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  info.clearValue = clear;
  return info;
}

void begin_rendering(VkCommandBuffer cmd, VkRect2D area, const std::vector<VkRenderingAttachmentInfo>& colors,
                     const VkRenderingAttachmentInfo* depth, const VkRenderingAttachmentInfo* stencil) {
  VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
  info.renderArea = area;
  info.layerCount = 1;
  info.colorAttachmentCount = static_cast<uint32_t>(colors.size());
  info.pColorAttachments = colors.data();
  info.pDepthAttachment = depth;
  info.pStencilAttachment = stencil;
  vkCmdBeginRendering(cmd, &info);
}

namespace {

// Everything written before becomes readable by the copy; the layout becomes TRANSFER_SRC.
void prepare_for_copy_out(VkCommandBuffer cmd, const Image& image, VkImageLayout current_layout) {
  transition_image(cmd, image,
                   {current_layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_ACCESS_MEMORY_WRITE_BIT,
                    VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT, 0, 1});
}

// The buffer's contents become visible to the host after the copy.
void host_read_barrier(VkCommandBuffer cmd) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier,
                       0, nullptr, 0, nullptr);
}

uint32_t depth_texel_bytes(VkFormat format) { return format == VK_FORMAT_D16_UNORM ||
                                                      format == VK_FORMAT_D16_UNORM_S8_UINT ? 2 : 4; }

}  // namespace

ColorImage read_color(GpuContext& ctx, const Image& image, VkImageLayout current_layout,
                      const std::string& label) {
  const uint32_t texel_bytes = color_texel_bytes(image.format);
  const size_t byte_count = size_t(image.width) * image.height * texel_bytes;
  Buffer staging = create_buffer(ctx, byte_count, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    prepare_for_copy_out(cmd, image, current_layout);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {image.width, image.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer, 1,
                           &region);
    host_read_barrier(cmd);
  });
  ColorImage result;
  result.label = label;
  result.format = image.format;
  result.width = image.width;
  result.height = image.height;
  result.texel_bytes = texel_bytes;
  result.texels.resize(byte_count);
  std::memcpy(result.texels.data(), staging.mapped, byte_count);
  return result;
}

DepthStencilImage read_depth_stencil(GpuContext& ctx, const Image& image, VkImageLayout current_layout) {
  POM_CHECK(is_depth_format(image.format), "read_depth_stencil needs a depth/stencil image");
  const size_t pixel_count = size_t(image.width) * image.height;
  const bool with_depth = (image.aspect & VK_IMAGE_ASPECT_DEPTH_BIT) != 0;
  const bool with_stencil = (image.aspect & VK_IMAGE_ASPECT_STENCIL_BIT) != 0;
  const uint32_t depth_bytes = depth_texel_bytes(image.format);
  // Depth first, stencil after it at a 4-byte aligned offset (copies of depth/stencil
  // aspects need offsets that are multiples of 4).
  const VkDeviceSize depth_size = with_depth ? pixel_count * depth_bytes : 0;
  const VkDeviceSize stencil_offset = (depth_size + 3) & ~VkDeviceSize(3);
  const VkDeviceSize total = stencil_offset + (with_stencil ? pixel_count : 0);
  Buffer staging = create_buffer(ctx, total, VK_BUFFER_USAGE_TRANSFER_DST_BIT);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    prepare_for_copy_out(cmd, image, current_layout);
    std::vector<VkBufferImageCopy> regions;
    if (with_depth) {
      VkBufferImageCopy region{};
      region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
      region.imageExtent = {image.width, image.height, 1};
      regions.push_back(region);
    }
    if (with_stencil) {
      VkBufferImageCopy region{};
      region.bufferOffset = stencil_offset;
      region.imageSubresource = {VK_IMAGE_ASPECT_STENCIL_BIT, 0, 0, 1};
      region.imageExtent = {image.width, image.height, 1};
      regions.push_back(region);
    }
    vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer,
                           static_cast<uint32_t>(regions.size()), regions.data());
    host_read_barrier(cmd);
  });

  DepthStencilImage result;
  result.format = image.format;
  result.width = image.width;
  result.height = image.height;
  const uint8_t* bytes = static_cast<const uint8_t*>(staging.mapped);
  if (with_depth) {
    result.depth_bits.resize(pixel_count);
    result.depth.resize(pixel_count);
    for (size_t i = 0; i < pixel_count; ++i) {
      uint32_t raw = 0;
      std::memcpy(&raw, bytes + i * depth_bytes, depth_bytes);
      if (image.format == VK_FORMAT_D32_SFLOAT || image.format == VK_FORMAT_D32_SFLOAT_S8_UINT) {
        result.depth_bits[i] = raw;
        std::memcpy(&result.depth[i], &raw, 4);
      } else if (depth_bytes == 2) {
        result.depth_bits[i] = raw;
        result.depth[i] = float(raw) / 65535.0f;
      } else {
        // D24 is copied out as 32 bits with the top 8 undefined.
        result.depth_bits[i] = raw & 0xFFFFFFu;
        result.depth[i] = float(result.depth_bits[i]) / 16777215.0f;
      }
    }
  }
  if (with_stencil) result.stencil.assign(bytes + stencil_offset, bytes + stencil_offset + pixel_count);
  return result;
}

}  // namespace pom::harness
