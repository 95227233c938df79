// The loader interface of VK_LAYER_POMEGRANATE_sort_everywhere: interface negotiation and
// vkGetInstanceProcAddr / vkGetDeviceProcAddr. These three are the only exported symbols
// (see exports.map).
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include "entry_points.h"

extern "C" {

__attribute__((visibility("default"))) VKAPI_ATTR VkResult VKAPI_CALL
vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* interface) {
  if (!interface || interface->sType != LAYER_NEGOTIATE_INTERFACE_STRUCT) return VK_ERROR_INITIALIZATION_FAILED;
  if (interface->loaderLayerInterfaceVersion < 2) return VK_ERROR_INITIALIZATION_FAILED;
  interface->loaderLayerInterfaceVersion = 2;
  interface->pfnGetInstanceProcAddr = pom::layer_GetInstanceProcAddr;
  interface->pfnGetDeviceProcAddr = pom::layer_GetDeviceProcAddr;
  interface->pfnGetPhysicalDeviceProcAddr = nullptr;
  return VK_SUCCESS;
}

__attribute__((visibility("default"))) VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL
vkGetInstanceProcAddr(VkInstance instance, const char* name) {
  return pom::layer_GetInstanceProcAddr(instance, name);
}

__attribute__((visibility("default"))) VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL
vkGetDeviceProcAddr(VkDevice device, const char* name) {
  return pom::layer_GetDeviceProcAddr(device, name);
}

}  // extern "C"
