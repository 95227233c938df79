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

// The layer's translated shaders are SPIR-V 1.3 modules (the wrappers use subgroup quad
// operations, and the application's modules are linked into them), valid from Vulkan 1.1
// on. In pomegranate mode an application that asks for a 1.0 instance is given a 1.1 one;
// its own use of the API is unchanged by that. (Loaders since 1.1 accept any version; a
// 1.0 loader refuses it, and the instance is then made as asked.)
bool raise_to_vulkan_1_1(uint32_t requested) { return pomegranate_mode() && requested < VK_API_VERSION_1_1; }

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
  VkLayerInstanceLink* const next_link = chain->u.pLayerInfo;

  VkInstanceCreateInfo driver_info = *create_info;
  VkApplicationInfo app_info{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  if (create_info->pApplicationInfo) app_info = *create_info->pApplicationInfo;
  const uint32_t requested = app_info.apiVersion == 0 ? VK_API_VERSION_1_0 : app_info.apiVersion;
  VkResult r = VK_ERROR_INCOMPATIBLE_DRIVER;
  if (raise_to_vulkan_1_1(requested)) {
    app_info.apiVersion = VK_API_VERSION_1_1;
    driver_info.pApplicationInfo = &app_info;
    r = next_create(&driver_info, allocator, instance);
    if (r == VK_SUCCESS)
      POM_LOG_INFO("instance created as Vulkan 1.1 (the application asked for %u.%u): the layer's shaders need it",
                   VK_API_VERSION_MAJOR(requested), VK_API_VERSION_MINOR(requested));
    else if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
      POM_LOG_WARN("no Vulkan 1.1 instance available; the layer's render passes will go to the driver");
  }
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER) {
    chain->u.pLayerInfo = next_link;  // the layers below advanced it in the failed call
    app_info.apiVersion = requested;
    driver_info.pApplicationInfo = create_info->pApplicationInfo;
    r = next_create(&driver_info, allocator, instance);
  }
  if (r != VK_SUCCESS) return r;

  auto state = std::make_unique<InstanceState>();
  state->handle = *instance;
  state->api_version = app_info.apiVersion;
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

// The fragment processors' and the fragment wrappers' exactly rounded fused multiply-adds
// are double-precision arithmetic (compute_shaders/exact_fma.glsl): in pomegranate mode
// the layer enables shaderFloat64 where the device has it and the application did not.
// A VkPhysicalDeviceFeatures2 in the chain is the application's: it is changed for the
// driver's call only and restored after it, as the loader's link info is.
class Float64Enabler {
 public:
  Float64Enabler(const InstanceState& inst, VkPhysicalDevice physical_device, VkDeviceCreateInfo* info) {
    VkPhysicalDeviceFeatures supported{};
    inst.dispatch.GetPhysicalDeviceFeatures(physical_device, &supported);
    for (auto* s = static_cast<VkBaseOutStructure*>(const_cast<void*>(info->pNext)); s; s = s->pNext)
      if (s->sType == VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2)
        features2_ = reinterpret_cast<VkPhysicalDeviceFeatures2*>(s);
    VkBool32* flag = nullptr;
    if (features2_) {
      flag = &features2_->features.shaderFloat64;
    } else {
      if (info->pEnabledFeatures) features_ = *info->pEnabledFeatures;
      info->pEnabledFeatures = &features_;
      flag = &features_.shaderFloat64;
    }
    enabled_ = *flag == VK_TRUE;
    if (!pomegranate_mode() || enabled_ || !supported.shaderFloat64) return;
    restore_ = features2_ != nullptr;
    *flag = VK_TRUE;
    enabled_ = true;
  }
  ~Float64Enabler() {
    if (restore_) features2_->features.shaderFloat64 = VK_FALSE;
  }
  bool enabled() const { return enabled_; }

 private:
  VkPhysicalDeviceFeatures features_{};
  VkPhysicalDeviceFeatures2* features2_ = nullptr;
  bool enabled_ = false;
  bool restore_ = false;
};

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
  VkPhysicalDeviceProperties properties{};
  inst->dispatch.GetPhysicalDeviceProperties(physical_device, &properties);
  bool float64 = false;
  VkResult r;
  {
    Float64Enabler float64_enabler(*inst, physical_device, &driver_info);
    r = next_create(physical_device, &driver_info, allocator, device);
    float64 = float64_enabler.enabled();
  }
  if (r != VK_SUCCESS) return r;

  auto state = std::make_unique<DeviceState>();
  state->parallel_api_enabled = parallel_api;
  state->handle = *device;
  state->physical_device = physical_device;
  state->api_version = std::min(inst->api_version, properties.apiVersion);
  state->float64_enabled = float64;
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
