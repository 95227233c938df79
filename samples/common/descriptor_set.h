// One descriptor set with its own layout and pool, for the samples' few bindings:
// uniform buffers and combined image samplers, written once before the frames.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

namespace pom::samples {

struct DescriptorBinding {
  uint32_t binding;
  VkDescriptorType type;  // UNIFORM_BUFFER or COMBINED_IMAGE_SAMPLER
  VkShaderStageFlags stages;
};

class DescriptorSet {
 public:
  DescriptorSet(VkDevice device, const std::vector<DescriptorBinding>& bindings);
  ~DescriptorSet();
  DescriptorSet(const DescriptorSet&) = delete;
  DescriptorSet& operator=(const DescriptorSet&) = delete;

  VkDescriptorSetLayout layout() const { return layout_; }
  VkDescriptorSet set() const { return set_; }

  void write_uniform_buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize size) const;
  void write_image_sampler(uint32_t binding, VkImageView view, VkSampler sampler) const;

 private:
  VkDevice device_;
  VkDescriptorSetLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace pom::samples
