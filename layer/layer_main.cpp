// The loader interface of VK_LAYER_POMEGRANATE_sort_everywhere: interface negotiation and
// vkGetInstanceProcAddr / vkGetDeviceProcAddr. These three are the only exported symbols
// (see exports.map).
#include <dlfcn.h>
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include "entry_points.h"

namespace {

// The loader unloads a layer at every vkDestroyInstance and loads it again at the next
// vkCreateInstance. glslang, linked into the layer, takes thread-local-storage keys at
// every load and never gives them back: after about 500 loads in one process (a test
// harness, the fuzzer, an application that recreates its instance) pthread keys run out
// and every shader compile fails. The library marks itself RTLD_NODELETE on its first
// load instead, so it stays for the process: glslang is initialized once, and the
// settings are read once per process, as the README says.
void stay_loaded() {
  static bool pinned = false;
  if (pinned) return;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&stay_loaded), &info) && info.dli_fname)
    pinned = dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE) != nullptr;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) VKAPI_ATTR VkResult VKAPI_CALL
vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* interface) {
  stay_loaded();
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
