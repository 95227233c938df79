// GpuBuffer (gpu_buffer.h): creation, mapping, writes, release.
#include "gpu_buffer.h"

#include "vk_check.h"
#include "vulkan_context.h"

#include <algorithm>
#include <cstring>
#include <utility>

namespace pom::samples {

GpuBuffer::GpuBuffer(const VulkanContext& context, VkBufferUsageFlags usage, VkDeviceSize size, const void* data)
    : device_(context.device()), size_(std::max<VkDeviceSize>(size, 4)) {
  try {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size_;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    SAMPLE_CHECK_VK(vkCreateBuffer(device_, &info, nullptr, &buffer_));
    VkMemoryRequirements requirements{};
    vkGetBufferMemoryRequirements(device_, buffer_, &requirements);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = requirements.size;
    alloc.memoryTypeIndex = context.memory_type(
        requirements.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    SAMPLE_CHECK_VK(vkAllocateMemory(device_, &alloc, nullptr, &memory_));
    SAMPLE_CHECK_VK(vkBindBufferMemory(device_, buffer_, memory_, 0));
    SAMPLE_CHECK_VK(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
    if (data) write(data, size);
    else std::memset(mapped_, 0, static_cast<size_t>(size_));
  } catch (...) {
    release();
    throw;
  }
}

GpuBuffer::~GpuBuffer() { release(); }

GpuBuffer::GpuBuffer(GpuBuffer&& other) noexcept { *this = std::move(other); }

GpuBuffer& GpuBuffer::operator=(GpuBuffer&& other) noexcept {
  if (this != &other) {
    release();
    std::swap(device_, other.device_);
    std::swap(buffer_, other.buffer_);
    std::swap(memory_, other.memory_);
    std::swap(size_, other.size_);
    std::swap(mapped_, other.mapped_);
  }
  return *this;
}

void GpuBuffer::write(const void* data, VkDeviceSize size, VkDeviceSize offset) {
  SAMPLE_CHECK(offset + size <= size_, "GpuBuffer::write past the end of the buffer");
  std::memcpy(static_cast<char*>(mapped_) + offset, data, static_cast<size_t>(size));
}

void GpuBuffer::release() {
  if (device_ == VK_NULL_HANDLE) return;
  if (buffer_ != VK_NULL_HANDLE) vkDestroyBuffer(device_, buffer_, nullptr);
  if (memory_ != VK_NULL_HANDLE) vkFreeMemory(device_, memory_, nullptr);  // unmaps implicitly
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
  device_ = VK_NULL_HANDLE;
}

}  // namespace pom::samples
