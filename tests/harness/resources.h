// Resource helpers for scenes: host-visible buffers with upload, 2D colour/depth images with
// views, mipmapped textures uploaded from CPU data, samplers and shader modules. Every object
// is registered with the GpuContext, which destroys it at teardown.
#pragma once

#include "gpu_context.h"

#include <cstdint>
#include <vector>

namespace pom::harness {

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // persistently mapped (host-visible, coherent)
};

// A buffer of `size` bytes in host-visible coherent memory, mapped and zero-filled.
Buffer create_buffer(GpuContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage);
// A buffer holding a copy of `bytes`.
Buffer create_buffer_with_data(GpuContext& ctx, VkBufferUsageFlags usage, const void* bytes,
                               VkDeviceSize size);
template <typename T>
Buffer create_buffer_from(GpuContext& ctx, VkBufferUsageFlags usage, const std::vector<T>& items) {
  return create_buffer_with_data(ctx, usage, items.data(), sizeof(T) * items.size());
}

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;  // all mips, the aspects of `aspect` (depth+stencil views both)
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t mip_levels = 1;
  uint32_t layers = 1;  // 6 for a cube map
  VkImageAspectFlags aspect = 0;
};

bool is_depth_format(VkFormat format);
// Bytes per texel of the colour formats scenes render to or sample (the layer's attachment
// formats: RGBA8/BGRA8 UNORM and SRGB, R8, R8G8, RGBA16F, R32F, RG32F, RGBA32F, R32_UINT,
// A2B10G10R10); throws HarnessError for any other format.
uint32_t color_texel_bytes(VkFormat format);
bool has_stencil(VkFormat format);
VkImageAspectFlags aspect_of(VkFormat format);

// Generic 2D image (or cube map: 6 layers, a cube view); the view covers every mip level,
// layer and aspect of the format.
Image create_image(GpuContext& ctx, VkFormat format, uint32_t width, uint32_t height,
                   uint32_t mip_levels, VkImageUsageFlags usage, bool cube = false);
// Colour target usable as attachment, sampled image, and copy source/destination.
Image create_color_target(GpuContext& ctx, VkFormat format, uint32_t width, uint32_t height);
// Depth (or depth/stencil) attachment that can also be copied out for comparison.
Image create_depth_target(GpuContext& ctx, VkFormat format, uint32_t width, uint32_t height);

// Sampled texture whose mip levels come from the CPU: levels[i] holds the tightly packed texels
// of level i (width>>i by height>>i, at least 1; for a cube map the six faces of the level
// one after another, +X -X +Y -Y +Z -Z). Left in SHADER_READ_ONLY_OPTIMAL.
Image create_texture(GpuContext& ctx, VkFormat format, uint32_t width, uint32_t height,
                     const std::vector<std::vector<uint8_t>>& levels, bool cube = false);

struct SamplerDesc {
  VkFilter mag_filter = VK_FILTER_LINEAR;
  VkFilter min_filter = VK_FILTER_LINEAR;
  VkSamplerMipmapMode mipmap_mode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  VkSamplerAddressMode address_mode = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  float max_lod = VK_LOD_CLAMP_NONE;
  float max_anisotropy = 0.0f;  // > 1: anisotropyEnable with this maximum (needs samplerAnisotropy)
};
VkSampler create_sampler(GpuContext& ctx, const SamplerDesc& desc);

// Shader module from a SPIR-V array produced by pomegranate_compile_shaders.
VkShaderModule create_shader(GpuContext& ctx, const uint32_t* code, size_t size_bytes);
template <size_t N>
VkShaderModule create_shader(GpuContext& ctx, const uint32_t (&code)[N]) {
  return create_shader(ctx, code, sizeof(code));
}

}  // namespace pom::harness
