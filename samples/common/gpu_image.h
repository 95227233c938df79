// Device-local images with one view (colour / depth attachments, the 3D texture), and the
// staging upload that fills a sampled image and leaves it SHADER_READ_ONLY_OPTIMAL.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

namespace pom::samples {

class VulkanContext;

struct ImageDescription {
  VkImageType type = VK_IMAGE_TYPE_2D;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkExtent3D extent{1, 1, 1};
  VkImageUsageFlags usage = 0;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};

class GpuImage {
 public:
  GpuImage(const VulkanContext& context, const ImageDescription& description);
  ~GpuImage();
  GpuImage(const GpuImage&) = delete;
  GpuImage& operator=(const GpuImage&) = delete;

  VkImage image() const { return image_; }
  VkImageView view() const { return view_; }
  const ImageDescription& description() const { return description_; }

  // Copies `texels` (tightly packed, x fastest, then y, then z) into the whole image with a
  // staging buffer and a one-shot submission; the image ends SHADER_READ_ONLY_OPTIMAL for
  // the fragment stage. The image needs TRANSFER_DST usage.
  void upload(const VulkanContext& context, const std::vector<uint8_t>& texels);

 private:
  void release();

  VkDevice device_ = VK_NULL_HANDLE;
  ImageDescription description_;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
};

}  // namespace pom::samples
