// Host-visible, coherent buffers for the samples' vertex, index, uniform and staging data.
// Vulkan 1.0 core only; the memory stays mapped for the buffer's life.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <vector>

namespace pom::samples {

class VulkanContext;

class GpuBuffer {
 public:
  GpuBuffer() = default;
  // A buffer of `size` bytes (at least 4) with `usage`, filled from `data` when not null.
  GpuBuffer(const VulkanContext& context, VkBufferUsageFlags usage, VkDeviceSize size, const void* data = nullptr);
  template <typename T>
  GpuBuffer(const VulkanContext& context, VkBufferUsageFlags usage, const std::vector<T>& items)
      : GpuBuffer(context, usage, items.size() * sizeof(T), items.data()) {}
  ~GpuBuffer();
  GpuBuffer(GpuBuffer&& other) noexcept;
  GpuBuffer& operator=(GpuBuffer&& other) noexcept;
  GpuBuffer(const GpuBuffer&) = delete;
  GpuBuffer& operator=(const GpuBuffer&) = delete;

  VkBuffer buffer() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }
  void write(const void* data, VkDeviceSize size, VkDeviceSize offset = 0);

 private:
  void release();

  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

}  // namespace pom::samples
