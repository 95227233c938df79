// DescriptorSet (descriptor_set.h).
#include "descriptor_set.h"

#include "vk_check.h"

namespace pom::samples {

DescriptorSet::DescriptorSet(VkDevice device, const std::vector<DescriptorBinding>& bindings) : device_(device) {
  std::vector<VkDescriptorSetLayoutBinding> layout_bindings;
  std::vector<VkDescriptorPoolSize> sizes;
  for (const DescriptorBinding& b : bindings) {
    layout_bindings.push_back(VkDescriptorSetLayoutBinding{b.binding, b.type, 1, b.stages, nullptr});
    sizes.push_back(VkDescriptorPoolSize{b.type, 1});
  }
  VkDescriptorSetLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  layout_info.bindingCount = static_cast<uint32_t>(layout_bindings.size());
  layout_info.pBindings = layout_bindings.data();
  SAMPLE_CHECK_VK(vkCreateDescriptorSetLayout(device_, &layout_info, nullptr, &layout_));
  try {
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = static_cast<uint32_t>(sizes.size());
    pool_info.pPoolSizes = sizes.data();
    SAMPLE_CHECK_VK(vkCreateDescriptorPool(device_, &pool_info, nullptr, &pool_));
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool_;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &layout_;
    SAMPLE_CHECK_VK(vkAllocateDescriptorSets(device_, &alloc, &set_));
  } catch (...) {
    if (pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, pool_, nullptr);
    vkDestroyDescriptorSetLayout(device_, layout_, nullptr);
    throw;
  }
}

DescriptorSet::~DescriptorSet() {
  vkDestroyDescriptorPool(device_, pool_, nullptr);
  vkDestroyDescriptorSetLayout(device_, layout_, nullptr);
}

void DescriptorSet::write_uniform_buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize size) const {
  const VkDescriptorBufferInfo info{buffer, 0, size};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set_;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  write.pBufferInfo = &info;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

void DescriptorSet::write_image_sampler(uint32_t binding, VkImageView view, VkSampler sampler) const {
  const VkDescriptorImageInfo info{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set_;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &info;
  vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
}

}  // namespace pom::samples
