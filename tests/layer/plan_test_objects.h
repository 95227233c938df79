// The Vulkan objects the render-pass plan tests record with, all created through the
// in-process layer (so it tracks them) and destroyed in reverse order at the end of a
// test, so that the validation layer below sees a clean, leak-free application.
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <vector>

#include "in_process_layer.h"

namespace pomtest {

struct AttachmentImage {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

struct RenderPassDesc {
  std::vector<VkFormat> colors = {VK_FORMAT_R8G8B8A8_UNORM};
  VkFormat depth = VK_FORMAT_UNDEFINED;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

struct PipelineDesc {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkRenderPass render_pass = VK_NULL_HANDLE;  // VK_NULL_HANDLE: dynamic rendering
  std::vector<VkFormat> colors = {VK_FORMAT_R8G8B8A8_UNORM};
  VkFormat depth = VK_FORMAT_UNDEFINED;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  bool dynamic_viewport_scissor = true;
  std::vector<VkDynamicState> more_dynamic_states;  // after VIEWPORT and SCISSOR
  VkViewport static_viewport{0, 0, 64, 48, 0, 1};
  VkRect2D static_scissor{{0, 0}, {64, 48}};
  bool alpha_blend = false;
  bool depth_bias = false;
  VkPolygonMode polygon_mode = VK_POLYGON_MODE_FILL;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS;
  float specialized_scale = 0.5f;  // fragment shader constant_id 7
};

class TestObjects {
 public:
  explicit TestObjects(InProcessLayer& layer) : layer_(layer), vk_(layer.vk()) {}
  ~TestObjects();
  TestObjects(const TestObjects&) = delete;
  TestObjects& operator=(const TestObjects&) = delete;

  VkBuffer buffer(VkDeviceSize size, VkBufferUsageFlags usage);
  AttachmentImage image(VkFormat format, uint32_t width, uint32_t height, VkImageUsageFlags usage,
                        VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
  VkRenderPass render_pass(const RenderPassDesc& desc);
  VkFramebuffer framebuffer(VkRenderPass pass, const std::vector<VkImageView>& views, uint32_t width, uint32_t height);
  VkDescriptorSetLayout set_layout(VkDescriptorType type, VkShaderStageFlags stages);
  // One set layout at set 0 and a VERTEX push-constant range of 16 bytes.
  VkPipelineLayout pipeline_layout(VkDescriptorSetLayout set_layout);
  VkDescriptorSet descriptor_set(VkDescriptorSetLayout layout, VkDescriptorType type, VkBuffer buffer,
                                 VkDeviceSize range);
  VkShaderModule shader(const uint32_t* words, size_t bytes);
  VkPipeline pipeline(const PipelineDesc& desc);
  VkCommandBuffer command_buffer(VkCommandBufferLevel level = VK_COMMAND_BUFFER_LEVEL_PRIMARY);

 private:
  VkDeviceMemory bind_memory(const VkMemoryRequirements& requirements);
  void later(std::function<void()> destroy) { destroys_.push_back(std::move(destroy)); }

  InProcessLayer& layer_;
  const VulkanFunctions& vk_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
  VkShaderModule vertex_ = VK_NULL_HANDLE, fragment_ = VK_NULL_HANDLE;
  std::vector<std::function<void()>> destroys_;
};

}  // namespace pomtest
