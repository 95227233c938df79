// A small Vulkan context for the shader-translator tests: lavapipe with the features the
// translated and the reference pipelines need (transform feedback for vertex captures,
// shaderFloat64 for the exact-fma interpolation, draw parameters, subgroup quads), plus
// buffers, images and the compute/graphics pipelines the tests build. The image harness's
// GpuContext cannot be used: its device does not enable transform feedback.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace pom::shader_test {

void check_vk(VkResult result, const char* call, const char* file, int line);
#define SHADER_TEST_VK(call) ::pom::shader_test::check_vk((call), #call, __FILE__, __LINE__)

struct GpuBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;
};

struct GpuImage {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0, height = 0, mip_levels = 1, layers = 1;
};

class ShaderGpu {
 public:
  ShaderGpu();
  ~ShaderGpu();
  ShaderGpu(const ShaderGpu&) = delete;
  ShaderGpu& operator=(const ShaderGpu&) = delete;

  VkDevice device() const { return device_; }
  VkPhysicalDevice physical_device() const { return physical_; }
  bool quad_ops_in_compute() const { return quad_in_compute_; }

  GpuBuffer buffer(VkDeviceSize size, VkBufferUsageFlags usage, const void* data = nullptr);
  // RGBA texture with the given mip levels (tightly packed texels per level), sampled.
  GpuImage texture(VkFormat format, uint32_t width, uint32_t height, const std::vector<std::vector<uint8_t>>& levels);
  // Cube map of size x size texels per face: faces[f][level] tightly packed, +X -X +Y -Y
  // +Z -Z; viewed as VK_IMAGE_VIEW_TYPE_CUBE, sampled.
  GpuImage cube_texture(VkFormat format, uint32_t size, const std::vector<std::vector<std::vector<uint8_t>>>& faces);
  GpuImage color_target(VkFormat format, uint32_t width, uint32_t height, VkImageUsageFlags extra_usage = 0);
  // D32_SFLOAT depth attachment, readable by read_depth (left in DEPTH_ATTACHMENT_OPTIMAL).
  GpuImage depth_target(uint32_t width, uint32_t height);
  VkSampler sampler(VkFilter filter, VkSamplerMipmapMode mip_mode, VkSamplerAddressMode address);
  VkShaderModule shader(const uint32_t* code, size_t size_bytes);
  VkDescriptorSetLayout set_layout(const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                   VkDescriptorSetLayoutCreateFlags flags = 0);
  // VK_KHR_push_descriptor, when the device has it (null otherwise).
  PFN_vkCmdPushDescriptorSetKHR push_descriptor_set() const { return push_descriptor_set_; }
  VkPipelineLayout pipeline_layout(const std::vector<VkDescriptorSetLayout>& sets,
                                   const std::vector<VkPushConstantRange>& push = {});
  VkDescriptorSet descriptor_set(VkDescriptorSetLayout layout);
  void write_buffer(VkDescriptorSet set, uint32_t binding, VkDescriptorType type, const GpuBuffer& buffer);
  void write_image(VkDescriptorSet set, uint32_t binding, VkImageView view, VkSampler sampler);
  // Any buffer descriptor type (uniform, storage, dynamic ones) over [offset, offset + range).
  void write_buffer_range(VkDescriptorSet set, uint32_t binding, VkDescriptorType type, const GpuBuffer& buffer,
                          VkDeviceSize offset, VkDeviceSize range);
  // An input attachment (VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT, SHADER_READ_ONLY_OPTIMAL).
  void write_input_attachment(VkDescriptorSet set, uint32_t binding, VkImageView view);
  // Separate sampled image (view, no sampler) or separate sampler (sampler, no view).
  void write_separate(VkDescriptorSet set, uint32_t binding, VkImageView view, VkSampler sampler);
  // A uniform or storage texel buffer view over the whole buffer.
  VkBufferView buffer_view(const GpuBuffer& buffer, VkFormat format);
  void write_texel_buffer(VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkBufferView view);
  VkPipeline compute_pipeline(const std::vector<uint32_t>& spirv, VkPipelineLayout layout);

  // Records with `record`, submits and waits.
  void run(const std::function<void(VkCommandBuffer)>& record);
  // Reads back mip 0 of a colour target (R32G32B32A32_SFLOAT: 4 words per pixel) left in
  // COLOR_ATTACHMENT_OPTIMAL.
  std::vector<uint32_t> read_image(const GpuImage& image);
  // Reads back a depth_target: one float's bits per pixel.
  std::vector<uint32_t> read_depth(const GpuImage& image);

  // Colour-image layout transition with a full barrier (all mips).
  static void transition(VkCommandBuffer cmd, const GpuImage& image, VkImageLayout from, VkImageLayout to);
  static void transition_depth(VkCommandBuffer cmd, const GpuImage& image, VkImageLayout from, VkImageLayout to);

  void defer(std::function<void()> destroy) { destroys_.push_back(std::move(destroy)); }

 private:
  void write_descriptor(VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                        const VkDescriptorBufferInfo* buffer, const VkDescriptorImageInfo* image);
  uint32_t memory_type(uint32_t bits, VkMemoryPropertyFlags flags) const;

  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t family_ = 0;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties memory_{};
  bool quad_in_compute_ = false;
  PFN_vkCmdPushDescriptorSetKHR push_descriptor_set_ = nullptr;
  std::vector<std::function<void()>> destroys_;
};

// Reads a whole GLSL/HLSL-compiled corpus array into a vector.
template <size_t N>
std::vector<uint32_t> words_of(const uint32_t (&code)[N]) {
  return std::vector<uint32_t>(code, code + N);
}

}  // namespace pom::shader_test
