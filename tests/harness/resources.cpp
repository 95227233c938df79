// Buffers, images, textures, samplers and shader modules for scenes. Every object is handed
// to GpuContext::defer_destroy right after creation so it is destroyed even when a later
// step of the scene throws.
#include "resources.h"

#include "check.h"
#include "commands.h"

#include <algorithm>
#include <cstring>

namespace pom::harness {

namespace {

VkDeviceMemory allocate_and_track(GpuContext& ctx, const VkMemoryRequirements& requirements,
                                  VkMemoryPropertyFlags properties) {
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = ctx.find_memory_type(requirements.memoryTypeBits, properties);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  POM_CHECK_VK(vkAllocateMemory(ctx.device(), &info, nullptr, &memory));
  VkDevice device = ctx.device();
  ctx.defer_destroy([device, memory] { vkFreeMemory(device, memory, nullptr); });
  return memory;
}

}  // namespace

Buffer create_buffer(GpuContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage) {
  VkDevice device = ctx.device();
  Buffer result;
  result.size = size;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  POM_CHECK_VK(vkCreateBuffer(device, &info, nullptr, &result.buffer));
  // Memory is registered before the buffer, so the buffer is destroyed first (reverse order).
  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device, result.buffer, &requirements);
  try {
    result.memory = allocate_and_track(ctx, requirements,
                                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  } catch (...) {
    vkDestroyBuffer(device, result.buffer, nullptr);
    throw;
  }
  VkBuffer buffer = result.buffer;
  ctx.defer_destroy([device, buffer] { vkDestroyBuffer(device, buffer, nullptr); });
  POM_CHECK_VK(vkBindBufferMemory(device, result.buffer, result.memory, 0));
  POM_CHECK_VK(vkMapMemory(device, result.memory, 0, VK_WHOLE_SIZE, 0, &result.mapped));
  std::memset(result.mapped, 0, static_cast<size_t>(size));
  return result;
}

Buffer create_buffer_with_data(GpuContext& ctx, VkBufferUsageFlags usage, const void* bytes,
                               VkDeviceSize size) {
  Buffer result = create_buffer(ctx, size, usage);
  std::memcpy(result.mapped, bytes, static_cast<size_t>(size));
  return result;
}

uint32_t color_texel_bytes(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8_UNORM: return 1;
    case VK_FORMAT_R8G8_UNORM: return 2;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32: return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT: return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
    default: throw_harness_failure("unsupported colour format " + std::to_string(format), __FILE__, __LINE__);
  }
}

bool is_depth_format(VkFormat format) {
  switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_S8_UINT:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
      return true;
    default:
      return false;
  }
}

bool has_stencil(VkFormat format) {
  return format == VK_FORMAT_S8_UINT || format == VK_FORMAT_D16_UNORM_S8_UINT ||
         format == VK_FORMAT_D24_UNORM_S8_UINT || format == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

VkImageAspectFlags aspect_of(VkFormat format) {
  if (!is_depth_format(format)) return VK_IMAGE_ASPECT_COLOR_BIT;
  VkImageAspectFlags aspect = format == VK_FORMAT_S8_UINT ? 0 : VK_IMAGE_ASPECT_DEPTH_BIT;
  if (has_stencil(format)) aspect |= VK_IMAGE_ASPECT_STENCIL_BIT;
  return aspect;
}

Image create_image(GpuContext& ctx, VkFormat format, uint32_t width, uint32_t height,
                   uint32_t mip_levels, VkImageUsageFlags usage, bool cube) {
  VkDevice device = ctx.device();
  Image result;
  result.format = format;
  result.width = width;
  result.height = height;
  result.mip_levels = mip_levels;
  result.layers = cube ? 6 : 1;
  result.aspect = aspect_of(format);

  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  if (cube) info.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = mip_levels;
  info.arrayLayers = result.layers;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  POM_CHECK_VK(vkCreateImage(device, &info, nullptr, &result.image));
  VkMemoryRequirements requirements{};
  vkGetImageMemoryRequirements(device, result.image, &requirements);
  try {
    result.memory = allocate_and_track(ctx, requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  } catch (...) {
    vkDestroyImage(device, result.image, nullptr);
    throw;
  }
  VkImage image = result.image;
  ctx.defer_destroy([device, image] { vkDestroyImage(device, image, nullptr); });
  POM_CHECK_VK(vkBindImageMemory(device, result.image, result.memory, 0));

  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = result.image;
  view_info.viewType = cube ? VK_IMAGE_VIEW_TYPE_CUBE : VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = format;
  view_info.subresourceRange = {result.aspect, 0, mip_levels, 0, result.layers};
  POM_CHECK_VK(vkCreateImageView(device, &view_info, nullptr, &result.view));
  VkImageView view = result.view;
  ctx.defer_destroy([device, view] { vkDestroyImageView(device, view, nullptr); });
  return result;
}

Image create_color_target(GpuContext& ctx, VkFormat format, uint32_t width, uint32_t height) {
  return create_image(ctx, format, width, height, 1,
                      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
}

Image create_depth_target(GpuContext& ctx, VkFormat format, uint32_t width, uint32_t height) {
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &props);
  POM_CHECK(props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT,
            "depth format " + std::to_string(format) + " is not a depth attachment format here");
  return create_image(ctx, format, width, height, 1,
                      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
}

Image create_texture(GpuContext& ctx, VkFormat format, uint32_t width, uint32_t height,
                     const std::vector<std::vector<uint8_t>>& levels, bool cube) {
  const uint32_t bytes_per_texel = color_texel_bytes(format);
  const uint32_t mip_levels = static_cast<uint32_t>(levels.size());
  POM_CHECK(mip_levels >= 1, "a texture needs at least one level");

  // One staging buffer holding every level, each at a 16-byte aligned offset.
  std::vector<VkBufferImageCopy> regions;
  VkDeviceSize staging_size = 0;
  for (uint32_t level = 0; level < mip_levels; ++level) {
    const uint32_t level_width = std::max(1u, width >> level);
    const uint32_t level_height = std::max(1u, height >> level);
    const uint32_t layers = cube ? 6 : 1;
    POM_CHECK(levels[level].size() == size_t(level_width) * level_height * bytes_per_texel * layers,
              "texture level " + std::to_string(level) + " has the wrong number of bytes");
    VkBufferImageCopy region{};
    region.bufferOffset = staging_size;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, layers};
    region.imageExtent = {level_width, level_height, 1};
    regions.push_back(region);
    staging_size += (levels[level].size() + 15) & ~VkDeviceSize(15);
  }
  Buffer staging = create_buffer(ctx, staging_size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  for (uint32_t level = 0; level < mip_levels; ++level)
    std::memcpy(static_cast<uint8_t*>(staging.mapped) + regions[level].bufferOffset,
                levels[level].data(), levels[level].size());

  Image texture = create_image(ctx, format, width, height, mip_levels,
                               VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, cube);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    transition_image(cmd, texture,
                     {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
                      VK_ACCESS_TRANSFER_WRITE_BIT});
    vkCmdCopyBufferToImage(cmd, staging.buffer, texture.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                           static_cast<uint32_t>(regions.size()), regions.data());
    transition_image(cmd, texture,
                     {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT});
  });
  return texture;
}

VkSampler create_sampler(GpuContext& ctx, const SamplerDesc& desc) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = desc.mag_filter;
  info.minFilter = desc.min_filter;
  info.mipmapMode = desc.mipmap_mode;
  info.addressModeU = desc.address_mode;
  info.addressModeV = desc.address_mode;
  info.addressModeW = desc.address_mode;
  info.maxLod = desc.max_lod;
  if (desc.max_anisotropy > 1.0f) {
    info.anisotropyEnable = VK_TRUE;
    info.maxAnisotropy = desc.max_anisotropy;
  }
  info.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK;
  VkSampler sampler = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler));
  VkDevice device = ctx.device();
  ctx.defer_destroy([device, sampler] { vkDestroySampler(device, sampler, nullptr); });
  return sampler;
}

VkShaderModule create_shader(GpuContext& ctx, const uint32_t* code, size_t size_bytes) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = size_bytes;
  info.pCode = code;
  VkShaderModule module = VK_NULL_HANDLE;
  POM_CHECK_VK(vkCreateShaderModule(ctx.device(), &info, nullptr, &module));
  VkDevice device = ctx.device();
  ctx.defer_destroy([device, module] { vkDestroyShaderModule(device, module, nullptr); });
  return module;
}

}  // namespace pom::harness
