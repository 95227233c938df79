// Tracking of the resources a render pass renders to and reads from (pomegranate mode):
// buffers, images, image views and swapchains and their images, with the usage patches
// of usage_patches.h applied at creation, and which samplers filter anisotropically.
// vkGetDevice{Buffer,Image}MemoryRequirements apply the same patch, so that memory sized
// from a create info before creation fits the resource the layer then creates.
#include <vector>

#include "entry_points.h"
#include "layer_state.h"
#include "tracking/usage_patches.h"

namespace pom {
namespace {

DeviceState* device_of(VkDevice device) { return find_device(dispatch_key(device)); }

VKAPI_ATTR VkResult VKAPI_CALL CreateBuffer(VkDevice device, const VkBufferCreateInfo* info,
                                            const VkAllocationCallbacks* allocator, VkBuffer* buffer) {
  DeviceState* state = device_of(device);
  VkBufferCreateInfo patched = *info;
  patched.usage = patched_buffer_usage(*info);
  VkResult r = state->dispatch.CreateBuffer(device, &patched, allocator, buffer);
  if (r != VK_SUCCESS) return r;
  auto b = std::make_shared<BufferState>();
  b->size = info->size;
  b->usage = patched.usage;
  b->application_usage = info->usage;
  state->objects.buffers.insert(*buffer, std::move(b));
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyBuffer(VkDevice device, VkBuffer buffer, const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  state->objects.buffers.erase(buffer);
  state->dispatch.DestroyBuffer(device, buffer, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateImage(VkDevice device, const VkImageCreateInfo* info,
                                           const VkAllocationCallbacks* allocator, VkImage* image) {
  DeviceState* state = device_of(device);
  VkImageCreateInfo patched = *info;
  patched.usage = patched_image_usage(*state, *info);
  VkResult r = state->dispatch.CreateImage(device, &patched, allocator, image);
  if (r != VK_SUCCESS) return r;
  auto i = std::make_shared<ImageState>();
  i->flags = info->flags;
  i->type = info->imageType;
  i->format = info->format;
  i->extent = info->extent;
  i->mip_levels = info->mipLevels;
  i->array_layers = info->arrayLayers;
  i->samples = info->samples;
  i->tiling = info->tiling;
  i->usage = patched.usage;
  i->application_usage = info->usage;
  state->objects.images.insert(*image, std::move(i));
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyImage(VkDevice device, VkImage image, const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  state->objects.images.erase(image);
  state->dispatch.DestroyImage(device, image, allocator);
}

VKAPI_ATTR void VKAPI_CALL GetDeviceBufferMemoryRequirements(VkDevice device, const VkDeviceBufferMemoryRequirements* info,
                                                             VkMemoryRequirements2* requirements) {
  DeviceState* state = device_of(device);
  VkBufferCreateInfo patched = *info->pCreateInfo;
  patched.usage = patched_buffer_usage(*info->pCreateInfo);
  VkDeviceBufferMemoryRequirements query = *info;
  query.pCreateInfo = &patched;
  state->dispatch.GetDeviceBufferMemoryRequirements(device, &query, requirements);
}

VKAPI_ATTR void VKAPI_CALL GetDeviceImageMemoryRequirements(VkDevice device, const VkDeviceImageMemoryRequirements* info,
                                                            VkMemoryRequirements2* requirements) {
  DeviceState* state = device_of(device);
  VkImageCreateInfo patched = *info->pCreateInfo;
  patched.usage = patched_image_usage(*state, *info->pCreateInfo);
  VkDeviceImageMemoryRequirements query = *info;
  query.pCreateInfo = &patched;
  state->dispatch.GetDeviceImageMemoryRequirements(device, &query, requirements);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateImageView(VkDevice device, const VkImageViewCreateInfo* info,
                                               const VkAllocationCallbacks* allocator, VkImageView* view) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.CreateImageView(device, info, allocator, view);
  if (r != VK_SUCCESS) return r;
  auto v = std::make_shared<ImageViewState>();
  v->image = info->image;
  v->view_type = info->viewType;
  v->format = info->format;
  v->components = info->components;
  v->range = info->subresourceRange;
  if (auto image = state->objects.images.find(info->image)) {
    if (v->range.levelCount == VK_REMAINING_MIP_LEVELS) v->range.levelCount = image->mip_levels - v->range.baseMipLevel;
    if (v->range.layerCount == VK_REMAINING_ARRAY_LAYERS)
      v->range.layerCount = image->array_layers - v->range.baseArrayLayer;
  }
  state->objects.image_views.insert(*view, std::move(v));
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyImageView(VkDevice device, VkImageView view, const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  state->objects.image_views.erase(view);
  state->dispatch.DestroyImageView(device, view, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateQueryPool(VkDevice device, const VkQueryPoolCreateInfo* info,
                                               const VkAllocationCallbacks* allocator, VkQueryPool* pool) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.CreateQueryPool(device, info, allocator, pool);
  if (r != VK_SUCCESS) return r;
  auto q = std::make_shared<QueryPoolState>();
  q->type = info->queryType;
  q->count = info->queryCount;
  state->objects.query_pools.insert(*pool, std::move(q));
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyQueryPool(VkDevice device, VkQueryPool pool, const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  state->objects.query_pools.erase(pool);
  state->dispatch.DestroyQueryPool(device, pool, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateSampler(VkDevice device, const VkSamplerCreateInfo* info,
                                             const VkAllocationCallbacks* allocator, VkSampler* sampler) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.CreateSampler(device, info, allocator, sampler);
  if (r != VK_SUCCESS) return r;
  // lavapipe passes maxAnisotropy on only with anisotropyEnable (else 1), and llvmpipe
  // takes the EWA path only for a value above 1 (lp_sampler_static_sampler_state).
  state->objects.samplers.created(*sampler, info->anisotropyEnable && info->maxAnisotropy > 1.0f);
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroySampler(VkDevice device, VkSampler sampler, const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  state->objects.samplers.destroyed(sampler);
  state->dispatch.DestroySampler(device, sampler, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateSwapchainKHR(VkDevice device, const VkSwapchainCreateInfoKHR* info,
                                                  const VkAllocationCallbacks* allocator, VkSwapchainKHR* swapchain) {
  DeviceState* state = device_of(device);
  VkSwapchainCreateInfoKHR patched = *info;
  patched.imageUsage = patched_swapchain_usage(*state, *info);
  VkResult r = state->dispatch.CreateSwapchainKHR(device, &patched, allocator, swapchain);
  if (r != VK_SUCCESS) return r;
  auto s = std::make_shared<SwapchainState>();
  s->format = info->imageFormat;
  s->extent = info->imageExtent;
  s->array_layers = info->imageArrayLayers;
  s->usage = patched.imageUsage;
  s->application_usage = info->imageUsage;
  s->flags = info->flags;
  state->objects.swapchains.insert(*swapchain, std::move(s));
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroySwapchainKHR(VkDevice device, VkSwapchainKHR swapchain,
                                               const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  if (auto s = state->objects.swapchains.erase(swapchain)) {
    for (VkImage image : s->images) state->objects.images.erase(image);  // the swapchain owns them
  }
  state->dispatch.DestroySwapchainKHR(device, swapchain, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL GetSwapchainImagesKHR(VkDevice device, VkSwapchainKHR swapchain, uint32_t* count,
                                                     VkImage* images) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.GetSwapchainImagesKHR(device, swapchain, count, images);
  if ((r != VK_SUCCESS && r != VK_INCOMPLETE) || !images) return r;
  auto known = state->objects.swapchains.find(swapchain);
  if (!known) return r;
  auto updated = std::make_shared<SwapchainState>(*known);
  for (uint32_t i = 0; i < *count; ++i) {
    auto image = std::make_shared<ImageState>();
    image->format = known->format;
    image->extent = {known->extent.width, known->extent.height, 1};
    image->array_layers = known->array_layers;
    image->usage = known->usage;
    image->application_usage = known->application_usage;
    image->swapchain_image = true;
    state->objects.images.insert(images[i], std::move(image));
    bool listed = false;
    for (VkImage v : updated->images) listed |= (v == images[i]);
    if (!listed) updated->images.push_back(images[i]);
  }
  state->objects.swapchains.insert(swapchain, std::move(updated));
  return r;
}

}  // namespace

PFN_vkCreateBuffer const layer_CreateBuffer = &CreateBuffer;
PFN_vkDestroyBuffer const layer_DestroyBuffer = &DestroyBuffer;
PFN_vkCreateImage const layer_CreateImage = &CreateImage;
PFN_vkDestroyImage const layer_DestroyImage = &DestroyImage;
PFN_vkGetDeviceBufferMemoryRequirements const layer_GetDeviceBufferMemoryRequirements =
    &GetDeviceBufferMemoryRequirements;
PFN_vkGetDeviceImageMemoryRequirements const layer_GetDeviceImageMemoryRequirements = &GetDeviceImageMemoryRequirements;
PFN_vkCreateImageView const layer_CreateImageView = &CreateImageView;
PFN_vkDestroyImageView const layer_DestroyImageView = &DestroyImageView;
PFN_vkCreateQueryPool const layer_CreateQueryPool = &CreateQueryPool;
PFN_vkDestroyQueryPool const layer_DestroyQueryPool = &DestroyQueryPool;
PFN_vkCreateSampler const layer_CreateSampler = &CreateSampler;
PFN_vkDestroySampler const layer_DestroySampler = &DestroySampler;
PFN_vkCreateSwapchainKHR const layer_CreateSwapchainKHR = &CreateSwapchainKHR;
PFN_vkDestroySwapchainKHR const layer_DestroySwapchainKHR = &DestroySwapchainKHR;
PFN_vkGetSwapchainImagesKHR const layer_GetSwapchainImagesKHR = &GetSwapchainImagesKHR;

}  // namespace pom
