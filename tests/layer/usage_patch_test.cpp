// The usage patches of pomegranate mode (layer/tracking/usage_patches.h), checked by the
// validation layer below ours: a vertex buffer created through the layer may be written
// into a storage-buffer descriptor with no validation error (and one created behind the
// layer's back may not, which shows validation is watching); attachment images get the
// transfer usages, except where Vulkan forbids them.
#include "plan_test_fixture.h"

namespace pomtest {
namespace {

class UsagePatch : public PlanFixture {};

void write_storage_descriptor(const VulkanFunctions& vk, VkDevice device, VkDescriptorSet set, VkBuffer buffer) {
  VkDescriptorBufferInfo info{buffer, 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  write.pBufferInfo = &info;
  vk.UpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

TEST_F(UsagePatch, VertexBufferCanBeBoundAsStorageBuffer) {
  VkBuffer vertices = objects_->buffer(256, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  VkBuffer indices = objects_->buffer(256, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  auto tracked_vertices = tracked().buffers.find(vertices);
  ASSERT_TRUE(tracked_vertices);
  EXPECT_EQ(tracked_vertices->application_usage, VkBufferUsageFlags(VK_BUFFER_USAGE_VERTEX_BUFFER_BIT));
  EXPECT_TRUE(tracked_vertices->usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);

  VkDescriptorSetLayout layout = objects_->set_layout(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT);
  VkDescriptorSet set = objects_->descriptor_set(layout, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, vertices, VK_WHOLE_SIZE);
  write_storage_descriptor(vk(), device(), set, indices);
  EXPECT_EQ(layer_->validation_errors(), 0u) << layer_->validation_messages();

  // The same buffer created below the layer has no STORAGE usage: validation must object.
  auto create_buffer = reinterpret_cast<PFN_vkCreateBuffer>(layer_->loader_device_function("vkCreateBuffer"));
  auto destroy_buffer = reinterpret_cast<PFN_vkDestroyBuffer>(layer_->loader_device_function("vkDestroyBuffer"));
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 256;
  info.usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
  VkBuffer unpatched = VK_NULL_HANDLE;
  POMTEST_VK(create_buffer(device(), &info, nullptr, &unpatched));
  VkMemoryRequirements requirements{};
  vk().GetBufferMemoryRequirements(device(), unpatched, &requirements);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = requirements.size;
  alloc.memoryTypeIndex = layer_->memory_type(requirements.memoryTypeBits, 0);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  POMTEST_VK(vk().AllocateMemory(device(), &alloc, nullptr, &memory));
  POMTEST_VK(vk().BindBufferMemory(device(), unpatched, memory, 0));
  write_storage_descriptor(vk(), device(), set, unpatched);
  EXPECT_GT(layer_->validation_errors(), 0u) << "validation did not see a buffer without STORAGE usage";
  expect_clean_validation_ = false;
  destroy_buffer(device(), unpatched, nullptr);
  vk().FreeMemory(device(), memory, nullptr);
}

TEST_F(UsagePatch, AttachmentImagesGetTransferUsage) {
  AttachmentImage color = objects_->image(VK_FORMAT_R8G8B8A8_UNORM, 16, 16, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
  AttachmentImage depth = objects_->image(VK_FORMAT_D32_SFLOAT, 16, 16, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
  AttachmentImage transient = objects_->image(
      VK_FORMAT_R8G8B8A8_UNORM, 16, 16, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT);
  AttachmentImage sampled = objects_->image(VK_FORMAT_R8G8B8A8_UNORM, 16, 16, VK_IMAGE_USAGE_SAMPLED_BIT);
  constexpr VkImageUsageFlags kTransfer = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  auto usage = [&](VkImage image) { return tracked().images.find(image)->usage; };
  EXPECT_EQ(usage(color.image) & kTransfer, kTransfer);
  EXPECT_EQ(usage(depth.image) & kTransfer, kTransfer);
  EXPECT_EQ(usage(transient.image) & kTransfer, 0u);  // transient images may have no other usage
  EXPECT_EQ(usage(sampled.image) & kTransfer, 0u);    // not an attachment
  EXPECT_EQ(tracked().images.find(color.image)->application_usage,
            VkImageUsageFlags(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT));
  auto view = tracked().image_views.find(color.view);
  ASSERT_TRUE(view);
  EXPECT_EQ(view->image, color.image);
  EXPECT_EQ(view->range.layerCount, 1u);
}

}  // namespace
}  // namespace pomtest
