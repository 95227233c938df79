// vkGetInstanceProcAddr / vkGetDeviceProcAddr of the layer: which of its entry points
// (dispatch/entry_points.h and the generated vkCmd* capture) it returns in the current
// mode, and the next layer's function otherwise; the functions of the layer's own
// extension only to a device that enabled it. In pom_layer_core, so that tests can
// run the layer in-process; layer_main.cpp exports them to the loader.
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <cstring>
#include <string_view>

#include "commands.gen.h"
#include "common/settings.h"
#include "entry_points.h"
#include "layer_state.h"

namespace pom {
namespace {

enum Intercept { ALWAYS, CAPTURE, POMEGRANATE };

bool intercepted(Intercept intercept) {
  switch (intercept) {
    case ALWAYS: return true;
    case CAPTURE: return capturing();
    case POMEGRANATE: return pomegranate_mode();
  }
  return false;
}

struct EntryPoint {
  const char* name;
  PFN_vkVoidFunction function;
  Intercept intercept;
};

const EntryPoint kInstanceEntryPoints[] = {
#define POM_ENTRY(name, intercept) {"vk" #name, reinterpret_cast<PFN_vkVoidFunction>(layer_##name), intercept},
    POM_INSTANCE_ENTRY_POINTS(POM_ENTRY)
#undef POM_ENTRY
};

const EntryPoint kDeviceEntryPoints[] = {
#define POM_ENTRY(name, intercept) {"vk" #name, reinterpret_cast<PFN_vkVoidFunction>(layer_##name), intercept},
    POM_DEVICE_ENTRY_POINTS(POM_ENTRY)
#undef POM_ENTRY
};

// The intercept kind of the device entry point `name` (without "vk").
constexpr Intercept device_intercept(const char* name) {
#define POM_KIND(entry, intercept) \
  if (std::string_view(name) == #entry) return intercept;
  POM_DEVICE_ENTRY_POINTS(POM_KIND)
#undef POM_KIND
  return ALWAYS;
}

// VK_POMEGRANATE_parallel_api (intercept kind PARALLEL_API in dispatch/entry_points.h).
const EntryPoint kParallelApiEntryPoints[] = {
#define POM_ENTRY(name) {"vk" #name, reinterpret_cast<PFN_vkVoidFunction>(layer_##name), CAPTURE},
    POM_DEVICE_LAYER_ENTRY_POINTS(POM_ENTRY)
#undef POM_ENTRY
};

const EntryPoint kDeviceEntryPointAliases[] = {
#define POM_ALIAS(name, alias) {alias, reinterpret_cast<PFN_vkVoidFunction>(layer_##name), device_intercept(#name)},
    POM_DEVICE_ENTRY_POINT_ALIASES(POM_ALIAS)
#undef POM_ALIAS
};

template <size_t N>
PFN_vkVoidFunction lookup(const EntryPoint (&table)[N], const char* name) {
  for (const EntryPoint& e : table) {
    if (std::strcmp(e.name, name) == 0) return intercepted(e.intercept) ? e.function : nullptr;
  }
  return nullptr;
}

// The layer's implementation of a device-level function, or nullptr.
PFN_vkVoidFunction device_function(const char* name) {
  if (PFN_vkVoidFunction f = lookup(kDeviceEntryPoints, name)) return f;
  if (PFN_vkVoidFunction f = lookup(kDeviceEntryPointAliases, name)) return f;
  if (capturing() && std::strncmp(name, "vkCmd", 5) == 0) return captured_command_entry_point(name);
  return nullptr;
}

}  // namespace

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetDeviceProcAddrImpl(VkDevice device, const char* name) {
  DeviceState* state = device ? find_device(dispatch_key(device)) : nullptr;
  if (!state) return nullptr;
  // The driver has none of the extension's functions: they are the layer's alone.
  if (PFN_vkVoidFunction own = lookup(kParallelApiEntryPoints, name))
    return state->parallel_api_enabled ? own : nullptr;
  PFN_vkVoidFunction next = state->dispatch.GetDeviceProcAddr(device, name);
  // Only functions the device really has: an extension that is not enabled stays absent.
  if (!next) return nullptr;
  if (PFN_vkVoidFunction own = device_function(name)) return own;
  if (capturing() && std::strncmp(name, "vkCmd", 5) == 0) {
    log_once(LogLevel::warn, std::string("uncaptured:") + name,
             "%s is not captured by the layer; it is forwarded to the driver and bypasses replay", name);
  }
  return next;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetInstanceProcAddrImpl(VkInstance instance, const char* name) {
  if (PFN_vkVoidFunction own = lookup(kInstanceEntryPoints, name)) return own;
  if (PFN_vkVoidFunction own = device_function(name)) return own;
  // The loader asks for device extension functions through vkGetInstanceProcAddr too.
  if (PFN_vkVoidFunction own = lookup(kParallelApiEntryPoints, name)) return own;
  InstanceState* state = instance ? find_instance(dispatch_key(instance)) : nullptr;
  if (!state) return nullptr;
  return state->dispatch.GetInstanceProcAddr(instance, name);
}

PFN_vkGetInstanceProcAddr const layer_GetInstanceProcAddr = &GetInstanceProcAddrImpl;
PFN_vkGetDeviceProcAddr const layer_GetDeviceProcAddr = &GetDeviceProcAddrImpl;

}  // namespace pom

