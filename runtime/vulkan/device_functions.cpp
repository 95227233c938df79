// Loading of the runtime's device-function table.
#include "vulkan/device_functions.h"

namespace pom::gpu {

bool DeviceFunctions::load(PFN_vkGetDeviceProcAddr get, VkDevice device, const char** missing) {
#define POM_GPU_LOAD(name)                                                   \
  name = reinterpret_cast<PFN_vk##name>(get(device, "vk" #name));            \
  if (!name) {                                                               \
    if (missing) *missing = "vk" #name;                                      \
    return false;                                                            \
  }
  POM_GPU_DEVICE_FUNCTIONS(POM_GPU_LOAD)
#undef POM_GPU_LOAD
  CmdPushDescriptorSetKHR = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(get(device, "vkCmdPushDescriptorSetKHR"));
  return true;
}

}  // namespace pom::gpu
