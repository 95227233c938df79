// Command-buffer helpers: allocation, one-shot submission with a fence, image layout
// barriers (classic and synchronization2), dynamic-rendering begin, and read-back of colour, depth and stencil
// images into CPU arrays.
#pragma once

#include "gpu_context.h"
#include "image_data.h"
#include "resources.h"

#include <functional>
#include <string>
#include <vector>

namespace pom::harness {

// Allocated from the context's pool (freed with it at teardown).
VkCommandBuffer allocate_command_buffer(GpuContext& ctx,
                                        VkCommandBufferLevel level = VK_COMMAND_BUFFER_LEVEL_PRIMARY);
void begin_command_buffer(VkCommandBuffer cmd,
                          VkCommandBufferUsageFlags flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT);
void end_command_buffer(VkCommandBuffer cmd);

// Submits one recorded primary command buffer and waits for it on a fresh fence.
void submit_and_wait(GpuContext& ctx, VkCommandBuffer cmd);

// Steady-state measurement (pom_render_bench --steady; never set by tests): with
// `repeats` > 0, begin_command_buffer drops ONE_TIME_SUBMIT and submit_and_wait, after the
// first submission, submits the same command buffer `repeats` more times, as an
// application submits a recorded frame again, timing each (submit to fence signalled).
void set_steady_state_repeats(uint32_t repeats);
// The times of the repeats since the last call, one list per repeated submit (and clears them).
std::vector<std::vector<double>> take_resubmit_times_ms();
// Allocates a command buffer, lets `record` fill it, submits, waits and frees it.
void submit_one_shot(GpuContext& ctx, const std::function<void(VkCommandBuffer)>& record);

struct LayoutTransition {
  VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout new_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags src_stage = VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT;
  VkAccessFlags src_access = 0;
  VkPipelineStageFlags dst_stage = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT;
  VkAccessFlags dst_access = 0;
  uint32_t base_mip = 0;
  uint32_t mip_count = VK_REMAINING_MIP_LEVELS;
};
// vkCmdPipelineBarrier with one image memory barrier over all of the image's aspects.
void transition_image(VkCommandBuffer cmd, const Image& image, const LayoutTransition& transition);

struct LayoutTransition2 {
  VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout new_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 src_stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 src_access = VK_ACCESS_2_NONE;
  VkPipelineStageFlags2 dst_stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 dst_access = VK_ACCESS_2_NONE;
};
// vkCmdPipelineBarrier2 (synchronization2) with one image memory barrier.
void transition_image2(VkCommandBuffer cmd, const Image& image, const LayoutTransition2& transition);

// Dynamic rendering (vkCmdBeginRendering): an attachment that stores its result.
VkRenderingAttachmentInfo rendering_attachment(const Image& image, VkImageLayout layout, VkAttachmentLoadOp load_op,
                                               VkClearValue clear = {});
// Begins rendering over `area` (one layer) with colour attachments and optional depth/stencil.
void begin_rendering(VkCommandBuffer cmd, VkRect2D area, const std::vector<VkRenderingAttachmentInfo>& colors,
                     const VkRenderingAttachmentInfo* depth = nullptr,
                     const VkRenderingAttachmentInfo* stencil = nullptr);

// Reads mip 0 of a colour image that is currently in `current_layout` (all prior GPU work
// is made visible with a full barrier). Any format color_texel_bytes knows (resources.h).
ColorImage read_color(GpuContext& ctx, const Image& image, VkImageLayout current_layout,
                      const std::string& label = "color");
// Reads the depth and (if present) stencil aspects of a depth image.
DepthStencilImage read_depth_stencil(GpuContext& ctx, const Image& image, VkImageLayout current_layout);

}  // namespace pom::harness
