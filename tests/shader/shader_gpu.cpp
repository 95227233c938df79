// ShaderGpu: the shader tests' Vulkan context (see shader_gpu.h).
#include "shader_gpu.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace pom::shader_test {

void check_vk(VkResult result, const char* call, const char* file, int line) {
  if (result != VK_SUCCESS)
    throw std::runtime_error(std::string(call) + " returned " + std::to_string(int(result)) + " at " + file + ":" +
                             std::to_string(line));
}

ShaderGpu::ShaderGpu() {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "pom_shader_tests";
  app.apiVersion = VK_API_VERSION_1_3;
  VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instance_info.pApplicationInfo = &app;
  SHADER_TEST_VK(vkCreateInstance(&instance_info, nullptr, &instance_));
  uint32_t count = 0;
  SHADER_TEST_VK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
  if (count == 0) throw std::runtime_error("no Vulkan device");
  std::vector<VkPhysicalDevice> devices(count);
  SHADER_TEST_VK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()));
  physical_ = devices[0];
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &subgroup;
  vkGetPhysicalDeviceProperties2(physical_, &props);
  quad_in_compute_ = (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_QUAD_BIT) &&
                     (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) && subgroup.subgroupSize >= 4;

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_, &family_count, families.data());
  for (uint32_t i = 0; i < family_count; ++i)
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT & VK_QUEUE_GRAPHICS_BIT) {
      family_ = i;
      break;
    }

  VkPhysicalDeviceTransformFeedbackFeaturesEXT xfb{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_TRANSFORM_FEEDBACK_FEATURES_EXT};
  xfb.transformFeedback = VK_TRUE;
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.pNext = &xfb;
  f13.dynamicRendering = VK_TRUE;
  f13.shaderDemoteToHelperInvocation = VK_TRUE;
  f13.shaderTerminateInvocation = VK_TRUE;
  VkPhysicalDeviceVulkan11Features f11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  f11.pNext = &f13;
  f11.shaderDrawParameters = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &f11;
  features.features.shaderFloat64 = VK_TRUE;
  features.features.shaderClipDistance = VK_TRUE;
  features.features.shaderCullDistance = VK_TRUE;
  features.features.fragmentStoresAndAtomics = VK_TRUE;
  features.features.vertexPipelineStoresAndAtomics = VK_TRUE;
  features.features.shaderStorageImageWriteWithoutFormat = VK_TRUE;
  float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  std::vector<const char*> extensions = {VK_EXT_TRANSFORM_FEEDBACK_EXTENSION_NAME};
  uint32_t extension_count = 0;
  vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extension_count, nullptr);
  std::vector<VkExtensionProperties> available(extension_count);
  vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extension_count, available.data());
  for (const VkExtensionProperties& e : available)
    if (std::string(e.extensionName) == VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME)
      extensions.push_back(VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
  VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  device_info.pNext = &features;
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  device_info.enabledExtensionCount = uint32_t(extensions.size());
  device_info.ppEnabledExtensionNames = extensions.data();
  SHADER_TEST_VK(vkCreateDevice(physical_, &device_info, nullptr, &device_));
  if (extensions.size() > 1)
    push_descriptor_set_ = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
  vkGetDeviceQueue(device_, family_, 0, &queue_);

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool_info.queueFamilyIndex = family_;
  SHADER_TEST_VK(vkCreateCommandPool(device_, &pool_info, nullptr, &pool_));
  // Sets are never freed during a test run: room for every case of the corpus.
  std::vector<VkDescriptorPoolSize> sizes = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1024},
                                             {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 256},
                                             {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 256},
                                             {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 512},
                                             {VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, 256},
                                             {VK_DESCRIPTOR_TYPE_SAMPLER, 256},
                                             {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 256},
                                             {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 16},
                                             {VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT, 16}};
  VkDescriptorPoolCreateInfo dp{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dp.maxSets = 512;
  dp.poolSizeCount = uint32_t(sizes.size());
  dp.pPoolSizes = sizes.data();
  SHADER_TEST_VK(vkCreateDescriptorPool(device_, &dp, nullptr, &descriptor_pool_));
}

ShaderGpu::~ShaderGpu() {
  if (device_) vkDeviceWaitIdle(device_);
  for (auto it = destroys_.rbegin(); it != destroys_.rend(); ++it) (*it)();
  if (descriptor_pool_) vkDestroyDescriptorPool(device_, descriptor_pool_, nullptr);
  if (pool_) vkDestroyCommandPool(device_, pool_, nullptr);
  if (device_) vkDestroyDevice(device_, nullptr);
  if (instance_) vkDestroyInstance(instance_, nullptr);
}

uint32_t ShaderGpu::memory_type(uint32_t bits, VkMemoryPropertyFlags flags) const {
  for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i)
    if ((bits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & flags) == flags) return i;
  throw std::runtime_error("no suitable memory type");
}

GpuBuffer ShaderGpu::buffer(VkDeviceSize size, VkBufferUsageFlags usage, const void* data) {
  GpuBuffer b;
  b.size = size;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  SHADER_TEST_VK(vkCreateBuffer(device_, &info, nullptr, &b.buffer));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device_, b.buffer, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  SHADER_TEST_VK(vkAllocateMemory(device_, &alloc, nullptr, &b.memory));
  SHADER_TEST_VK(vkBindBufferMemory(device_, b.buffer, b.memory, 0));
  SHADER_TEST_VK(vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
  if (data)
    std::memcpy(b.mapped, data, size);
  else
    std::memset(b.mapped, 0, size);
  VkDevice d = device_;
  defer([d, b] {
    vkDestroyBuffer(d, b.buffer, nullptr);
    vkFreeMemory(d, b.memory, nullptr);
  });
  return b;
}

// The one depth format the tests use is D32_SFLOAT; everything else is colour.
static VkImageAspectFlags aspect_of(VkFormat format) {
  return format == VK_FORMAT_D32_SFLOAT ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

// A 2D image (cube = false) or a cube map of 6 layers (cube = true), with one view.
static GpuImage make_image(ShaderGpu& gpu, VkDevice device, VkFormat format, uint32_t width, uint32_t height,
                           uint32_t mips, VkImageUsageFlags usage,
                           const std::function<uint32_t(uint32_t, VkMemoryPropertyFlags)>& memory_type,
                           bool cube = false) {
  GpuImage image;
  image.format = format;
  image.width = width;
  image.height = height;
  image.mip_levels = mips;
  image.layers = cube ? 6 : 1;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  if (cube) info.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = mips;
  info.arrayLayers = image.layers;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  SHADER_TEST_VK(vkCreateImage(device, &info, nullptr, &image.image));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device, image.image, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = memory_type(req.memoryTypeBits, 0);
  SHADER_TEST_VK(vkAllocateMemory(device, &alloc, nullptr, &image.memory));
  SHADER_TEST_VK(vkBindImageMemory(device, image.image, image.memory, 0));
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = image.image;
  view.viewType = cube ? VK_IMAGE_VIEW_TYPE_CUBE : VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {aspect_of(format), 0, mips, 0, image.layers};
  SHADER_TEST_VK(vkCreateImageView(device, &view, nullptr, &image.view));
  gpu.defer([device, image] {
    vkDestroyImageView(device, image.view, nullptr);
    vkDestroyImage(device, image.image, nullptr);
    vkFreeMemory(device, image.memory, nullptr);
  });
  return image;
}

static void barrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to, uint32_t mips,
                    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT, uint32_t layers = 1) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, mips, 0, layers};
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &b);
}

GpuImage ShaderGpu::texture(VkFormat format, uint32_t width, uint32_t height,
                            const std::vector<std::vector<uint8_t>>& levels) {
  auto mt = [this](uint32_t bits, VkMemoryPropertyFlags f) { return memory_type(bits, f); };
  GpuImage image = make_image(*this, device_, format, width, height, uint32_t(levels.size()),
                              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, mt);
  size_t total = 0;
  for (const auto& l : levels) total += l.size();
  std::vector<uint8_t> staging_data;
  for (const auto& l : levels) staging_data.insert(staging_data.end(), l.begin(), l.end());
  GpuBuffer staging = buffer(total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, staging_data.data());
  run([&](VkCommandBuffer cmd) {
    barrier(cmd, image.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, image.mip_levels);
    VkDeviceSize offset = 0;
    for (uint32_t i = 0; i < levels.size(); ++i) {
      VkBufferImageCopy region{};
      region.bufferOffset = offset;
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i, 0, 1};
      region.imageExtent = {std::max(1u, width >> i), std::max(1u, height >> i), 1};
      vkCmdCopyBufferToImage(cmd, staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
      offset += levels[i].size();
    }
    barrier(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
            image.mip_levels);
  });
  return image;
}

GpuImage ShaderGpu::cube_texture(VkFormat format, uint32_t size,
                                 const std::vector<std::vector<std::vector<uint8_t>>>& faces) {
  auto mt = [this](uint32_t bits, VkMemoryPropertyFlags f) { return memory_type(bits, f); };
  const uint32_t mips = uint32_t(faces[0].size());
  GpuImage image = make_image(*this, device_, format, size, size, mips,
                              VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, mt, true);
  std::vector<uint8_t> staging_data;
  for (const auto& face : faces)
    for (const auto& level : face) staging_data.insert(staging_data.end(), level.begin(), level.end());
  GpuBuffer staging = buffer(staging_data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, staging_data.data());
  run([&](VkCommandBuffer cmd) {
    barrier(cmd, image.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, mips,
            VK_IMAGE_ASPECT_COLOR_BIT, 6);
    VkDeviceSize offset = 0;
    for (uint32_t f = 0; f < 6; ++f)
      for (uint32_t i = 0; i < mips; ++i) {
        VkBufferImageCopy region{};
        region.bufferOffset = offset;
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i, f, 1};
        region.imageExtent = {std::max(1u, size >> i), std::max(1u, size >> i), 1};
        vkCmdCopyBufferToImage(cmd, staging.buffer, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
        offset += faces[f][i].size();
      }
    barrier(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, mips,
            VK_IMAGE_ASPECT_COLOR_BIT, 6);
  });
  return image;
}

GpuImage ShaderGpu::color_target(VkFormat format, uint32_t width, uint32_t height, VkImageUsageFlags extra_usage) {
  auto mt = [this](uint32_t bits, VkMemoryPropertyFlags f) { return memory_type(bits, f); };
  return make_image(*this, device_, format, width, height, 1,
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | extra_usage, mt);
}

GpuImage ShaderGpu::depth_target(uint32_t width, uint32_t height) {
  auto mt = [this](uint32_t bits, VkMemoryPropertyFlags f) { return memory_type(bits, f); };
  return make_image(*this, device_, VK_FORMAT_D32_SFLOAT, width, height, 1,
                    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, mt);
}

VkSampler ShaderGpu::sampler(VkFilter filter, VkSamplerMipmapMode mip_mode, VkSamplerAddressMode address) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = info.minFilter = filter;
  info.mipmapMode = mip_mode;
  info.addressModeU = info.addressModeV = info.addressModeW = address;
  info.maxLod = VK_LOD_CLAMP_NONE;
  VkSampler s;
  SHADER_TEST_VK(vkCreateSampler(device_, &info, nullptr, &s));
  VkDevice d = device_;
  defer([d, s] { vkDestroySampler(d, s, nullptr); });
  return s;
}

VkShaderModule ShaderGpu::shader(const uint32_t* code, size_t size_bytes) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = size_bytes;
  info.pCode = code;
  VkShaderModule m;
  SHADER_TEST_VK(vkCreateShaderModule(device_, &info, nullptr, &m));
  VkDevice d = device_;
  defer([d, m] { vkDestroyShaderModule(d, m, nullptr); });
  return m;
}

VkDescriptorSetLayout ShaderGpu::set_layout(const std::vector<VkDescriptorSetLayoutBinding>& bindings,
                                            VkDescriptorSetLayoutCreateFlags flags) {
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.flags = flags;
  info.bindingCount = uint32_t(bindings.size());
  info.pBindings = bindings.data();
  VkDescriptorSetLayout l;
  SHADER_TEST_VK(vkCreateDescriptorSetLayout(device_, &info, nullptr, &l));
  VkDevice d = device_;
  defer([d, l] { vkDestroyDescriptorSetLayout(d, l, nullptr); });
  return l;
}

VkPipelineLayout ShaderGpu::pipeline_layout(const std::vector<VkDescriptorSetLayout>& sets,
                                            const std::vector<VkPushConstantRange>& push) {
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = uint32_t(sets.size());
  info.pSetLayouts = sets.data();
  info.pushConstantRangeCount = uint32_t(push.size());
  info.pPushConstantRanges = push.data();
  VkPipelineLayout l;
  SHADER_TEST_VK(vkCreatePipelineLayout(device_, &info, nullptr, &l));
  VkDevice d = device_;
  defer([d, l] { vkDestroyPipelineLayout(d, l, nullptr); });
  return l;
}

VkDescriptorSet ShaderGpu::descriptor_set(VkDescriptorSetLayout layout) {
  VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  info.descriptorPool = descriptor_pool_;
  info.descriptorSetCount = 1;
  info.pSetLayouts = &layout;
  VkDescriptorSet s;
  SHADER_TEST_VK(vkAllocateDescriptorSets(device_, &info, &s));
  return s;
}

void ShaderGpu::write_descriptor(VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                                 const VkDescriptorBufferInfo* buffer, const VkDescriptorImageInfo* image) {
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pBufferInfo = buffer;
  w.pImageInfo = image;
  vkUpdateDescriptorSets(device_, 1, &w, 0, nullptr);
}

void ShaderGpu::write_buffer(VkDescriptorSet set, uint32_t binding, VkDescriptorType type, const GpuBuffer& b) {
  write_buffer_range(set, binding, type, b, 0, VK_WHOLE_SIZE);
}

void ShaderGpu::write_image(VkDescriptorSet set, uint32_t binding, VkImageView view, VkSampler s) {
  VkDescriptorImageInfo info{s, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  write_descriptor(set, binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, nullptr, &info);
}

void ShaderGpu::write_buffer_range(VkDescriptorSet set, uint32_t binding, VkDescriptorType type, const GpuBuffer& b,
                                   VkDeviceSize offset, VkDeviceSize range) {
  VkDescriptorBufferInfo info{b.buffer, offset, range};
  write_descriptor(set, binding, type, &info, nullptr);
}

void ShaderGpu::write_input_attachment(VkDescriptorSet set, uint32_t binding, VkImageView view) {
  VkDescriptorImageInfo info{VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  write_descriptor(set, binding, VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT, nullptr, &info);
}

void ShaderGpu::write_separate(VkDescriptorSet set, uint32_t binding, VkImageView view, VkSampler s) {
  VkDescriptorImageInfo info{s, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  write_descriptor(set, binding, view ? VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE : VK_DESCRIPTOR_TYPE_SAMPLER, nullptr, &info);
}

VkBufferView ShaderGpu::buffer_view(const GpuBuffer& b, VkFormat format) {
  VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  info.buffer = b.buffer;
  info.format = format;
  info.range = VK_WHOLE_SIZE;
  VkBufferView view;
  SHADER_TEST_VK(vkCreateBufferView(device_, &info, nullptr, &view));
  VkDevice d = device_;
  defer([d, view] { vkDestroyBufferView(d, view, nullptr); });
  return view;
}

void ShaderGpu::write_texel_buffer(VkDescriptorSet set, uint32_t binding, VkDescriptorType type, VkBufferView view) {
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pTexelBufferView = &view;
  vkUpdateDescriptorSets(device_, 1, &w, 0, nullptr);
}

VkPipeline ShaderGpu::compute_pipeline(const std::vector<uint32_t>& spirv, VkPipelineLayout layout) {
  VkShaderModule module = shader(spirv.data(), spirv.size() * 4);
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  info.layout = layout;
  VkPipeline p;
  SHADER_TEST_VK(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &p));
  VkDevice d = device_;
  defer([d, p] { vkDestroyPipeline(d, p, nullptr); });
  return p;
}

void ShaderGpu::run(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd;
  SHADER_TEST_VK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  SHADER_TEST_VK(vkBeginCommandBuffer(cmd, &begin));
  record(cmd);
  VkMemoryBarrier mb{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  mb.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  mb.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &mb, 0, nullptr, 0,
                       nullptr);
  SHADER_TEST_VK(vkEndCommandBuffer(cmd));
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  SHADER_TEST_VK(vkCreateFence(device_, &fence_info, nullptr, &fence));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  VkResult result = vkQueueSubmit(queue_, 1, &submit, fence);
  if (result == VK_SUCCESS) result = vkWaitForFences(device_, 1, &fence, VK_TRUE, UINT64_MAX);
  vkDestroyFence(device_, fence, nullptr);
  vkFreeCommandBuffers(device_, pool_, 1, &cmd);
  SHADER_TEST_VK(result);
}

void ShaderGpu::transition(VkCommandBuffer cmd, const GpuImage& image, VkImageLayout from, VkImageLayout to) {
  barrier(cmd, image.image, from, to, image.mip_levels);
}

std::vector<uint32_t> ShaderGpu::read_image(const GpuImage& image) {
  VkDeviceSize size = VkDeviceSize(image.width) * image.height * 16;
  GpuBuffer staging = buffer(size, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  run([&](VkCommandBuffer cmd) {
    barrier(cmd, image.image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, 1);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {image.width, image.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer, 1, &region);
  });
  std::vector<uint32_t> out(size / 4);
  std::memcpy(out.data(), staging.mapped, size);
  return out;
}

std::vector<uint32_t> ShaderGpu::read_depth(const GpuImage& image) {
  VkDeviceSize size = VkDeviceSize(image.width) * image.height * 4;
  GpuBuffer staging = buffer(size, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  run([&](VkCommandBuffer cmd) {
    barrier(cmd, image.image, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, 1,
            VK_IMAGE_ASPECT_DEPTH_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
    region.imageExtent = {image.width, image.height, 1};
    vkCmdCopyImageToBuffer(cmd, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.buffer, 1, &region);
  });
  std::vector<uint32_t> out(size / 4);
  std::memcpy(out.data(), staging.mapped, size);
  return out;
}

void ShaderGpu::transition_depth(VkCommandBuffer cmd, const GpuImage& image, VkImageLayout from, VkImageLayout to) {
  barrier(cmd, image.image, from, to, 1, VK_IMAGE_ASPECT_DEPTH_BIT);
}

}  // namespace pom::shader_test
