// Instance-level entry points: instance and device creation through the layer chain,
// and the device extension list the application sees: the driver's, less the extensions
// whose commands cannot be captured, plus the layer's own VK_POMEGRANATE_parallel_api
// when it captures (in passthrough mode nothing is captured, so nothing could resolve it).
#include <vulkan/vk_layer.h>
#include <vulkan/vk_pomegranate_parallel_api.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "commands.gen.h"
#include "common/log.h"
#include "common/settings.h"
#include "entry_points.h"
#include "layer_state.h"

namespace pom {
namespace {

constexpr const char* kLayerName = "VK_LAYER_POMEGRANATE_sort_everywhere";

template <typename ChainInfo, typename StructType>
ChainInfo* find_chain_info(const void* pnext, StructType stype, VkLayerFunction function) {
  auto* info = static_cast<ChainInfo*>(const_cast<void*>(pnext));
  while (info && !(info->sType == stype && info->function == function)) {
    info = static_cast<ChainInfo*>(const_cast<void*>(info->pNext));
  }
  return info;
}

bool extension_hidden(const char* name) {
  if (!capturing()) return false;
  for (uint32_t i = 0; i < kExtensionsWithUncapturedCommandsCount; ++i) {
    if (std::strcmp(kExtensionsWithUncapturedCommands[i], name) == 0) return true;
  }
  return false;
}

constexpr VkExtensionProperties kParallelApiExtension = {VK_POMEGRANATE_PARALLEL_API_EXTENSION_NAME,
                                                        VK_POMEGRANATE_PARALLEL_API_SPEC_VERSION};

bool is_parallel_api(const char* name) { return std::strcmp(name, VK_POMEGRANATE_PARALLEL_API_EXTENSION_NAME) == 0; }

// Copies `all` out with the vkEnumerate* count/incomplete protocol.
VkResult write_extensions(const std::vector<VkExtensionProperties>& all, uint32_t* count,
                          VkExtensionProperties* properties) {
  if (!properties) {
    *count = static_cast<uint32_t>(all.size());
    return VK_SUCCESS;
  }
  uint32_t written = std::min<uint32_t>(*count, static_cast<uint32_t>(all.size()));
  std::copy(all.begin(), all.begin() + written, properties);
  *count = written;
  return written < all.size() ? VK_INCOMPLETE : VK_SUCCESS;
}

void announce_mode() {
  const Settings& s = settings();
  POM_LOG_INFO("mode %s, %u pipelines", mode_name(s.mode), s.pipelines);
  if (!s.stats_path.empty()) POM_LOG_INFO("statistics go to %s", s.stats_path.c_str());
}

VKAPI_ATTR VkResult VKAPI_CALL CreateInstance(const VkInstanceCreateInfo* create_info,
                                              const VkAllocationCallbacks* allocator, VkInstance* instance) {
  announce_mode();
  auto* chain = find_chain_info<VkLayerInstanceCreateInfo>(create_info->pNext,
                                                           VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO,
                                                           VK_LAYER_LINK_INFO);
  if (!chain || !chain->u.pLayerInfo) {
    POM_LOG_ERROR("vkCreateInstance: no loader layer link info; is the layer loaded by the Vulkan loader?");
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  PFN_vkGetInstanceProcAddr next_gipa = chain->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  auto next_create = reinterpret_cast<PFN_vkCreateInstance>(next_gipa(VK_NULL_HANDLE, "vkCreateInstance"));
  if (!next_create) return VK_ERROR_INITIALIZATION_FAILED;
  chain->u.pLayerInfo = chain->u.pLayerInfo->pNext;  // the next layer reads its own link
  VkResult r = next_create(create_info, allocator, instance);
  if (r != VK_SUCCESS) return r;

  auto state = std::make_unique<InstanceState>();
  state->handle = *instance;
  state->dispatch.init(next_gipa, *instance);
  register_instance(std::move(state));
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyInstance(VkInstance instance, const VkAllocationCallbacks* allocator) {
  if (!instance) return;
  std::unique_ptr<InstanceState> state = unregister_instance(dispatch_key(instance));
  if (state) state->dispatch.DestroyInstance(instance, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL EnumerateDeviceExtensionProperties(VkPhysicalDevice physical_device,
                                                                  const char* layer_name, uint32_t* count,
                                                                  VkExtensionProperties* properties) {
  // (The loader answers a query naming this layer from the manifest's device_extensions;
  // this branch serves callers that reach the layer directly.)
  if (layer_name && std::strcmp(layer_name, kLayerName) == 0) {
    std::vector<VkExtensionProperties> own;
    if (capturing()) own.push_back(kParallelApiExtension);
    return write_extensions(own, count, properties);
  }
  InstanceState* inst = find_instance(dispatch_key(physical_device));
  if (!inst) return VK_ERROR_INITIALIZATION_FAILED;
  if (layer_name) return inst->dispatch.EnumerateDeviceExtensionProperties(physical_device, layer_name, count, properties);

  std::vector<VkExtensionProperties> all;
  uint32_t n = 0;
  VkResult r;
  do {
    r = inst->dispatch.EnumerateDeviceExtensionProperties(physical_device, nullptr, &n, nullptr);
    if (r != VK_SUCCESS) return r;
    all.resize(n);
    r = inst->dispatch.EnumerateDeviceExtensionProperties(physical_device, nullptr, &n, all.data());
  } while (r == VK_INCOMPLETE);
  if (r != VK_SUCCESS) return r;
  all.resize(n);
  all.erase(std::remove_if(all.begin(), all.end(),
                           [](const VkExtensionProperties& e) {
                             if (!extension_hidden(e.extensionName)) return false;
                             log_once(LogLevel::info, std::string("hide:") + e.extensionName,
                                      "hiding %s: its commands cannot be captured", e.extensionName);
                             return true;
                           }),
            all.end());
  // Like the extension layers, the layer's own extension is listed in the NULL-layer
  // query too, which is where applications look.
  if (capturing()) all.push_back(kParallelApiExtension);
  return write_extensions(all, count, properties);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateDevice(VkPhysicalDevice physical_device, const VkDeviceCreateInfo* create_info,
                                            const VkAllocationCallbacks* allocator, VkDevice* device) {
  // The driver does not know the layer's own extension: it is taken out of the list.
  std::vector<const char*> driver_extensions;
  bool parallel_api = false;
  for (uint32_t i = 0; i < create_info->enabledExtensionCount; ++i) {
    const char* name = create_info->ppEnabledExtensionNames[i];
    if (extension_hidden(name)) {
      POM_LOG_ERROR("vkCreateDevice: %s is not supported by the layer (its commands cannot be captured)", name);
      return VK_ERROR_EXTENSION_NOT_PRESENT;
    }
    if (!is_parallel_api(name)) {
      driver_extensions.push_back(name);
      continue;
    }
    if (!capturing()) {
      POM_LOG_ERROR("vkCreateDevice: %s is not available in passthrough mode (POMEGRANATE_MODE=passthrough "
                    "captures nothing, so nothing could resolve its commands)", name);
      return VK_ERROR_EXTENSION_NOT_PRESENT;
    }
    parallel_api = true;
  }
  VkDeviceCreateInfo driver_info = *create_info;
  driver_info.enabledExtensionCount = static_cast<uint32_t>(driver_extensions.size());
  driver_info.ppEnabledExtensionNames = driver_extensions.data();
  InstanceState* inst = find_instance(dispatch_key(physical_device));
  auto* link = find_chain_info<VkLayerDeviceCreateInfo>(create_info->pNext, VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO,
                                                        VK_LAYER_LINK_INFO);
  auto* loader_data = find_chain_info<VkLayerDeviceCreateInfo>(
      create_info->pNext, VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO, VK_LOADER_DATA_CALLBACK);
  if (!inst || !link || !link->u.pLayerInfo || !loader_data) {
    POM_LOG_ERROR("vkCreateDevice: missing loader chain information");
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  PFN_vkGetInstanceProcAddr next_gipa = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
  PFN_vkGetDeviceProcAddr next_gdpa = link->u.pLayerInfo->pfnNextGetDeviceProcAddr;
  auto next_create = reinterpret_cast<PFN_vkCreateDevice>(next_gipa(inst->handle, "vkCreateDevice"));
  if (!next_create) return VK_ERROR_INITIALIZATION_FAILED;
  link->u.pLayerInfo = link->u.pLayerInfo->pNext;
  VkResult r = next_create(physical_device, &driver_info, allocator, device);
  if (r != VK_SUCCESS) return r;

  auto state = std::make_unique<DeviceState>();
  state->parallel_api_enabled = parallel_api;
  state->handle = *device;
  state->physical_device = physical_device;
  state->instance = inst;
  state->set_loader_data = loader_data->u.pfnSetDeviceLoaderData;
  state->dispatch.init(next_gdpa, *device);
  state->submits.init(*device, &state->dispatch, state->set_loader_data);
  register_device(std::move(state));
  return VK_SUCCESS;
}

}  // namespace

PFN_vkCreateInstance const layer_CreateInstance = &CreateInstance;
PFN_vkDestroyInstance const layer_DestroyInstance = &DestroyInstance;
PFN_vkCreateDevice const layer_CreateDevice = &CreateDevice;
PFN_vkEnumerateDeviceExtensionProperties const layer_EnumerateDeviceExtensionProperties =
    &EnumerateDeviceExtensionProperties;

}  // namespace pom
