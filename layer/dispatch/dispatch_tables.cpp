// Initialisation of the dispatch tables from the next layer's vkGet*ProcAddr.
#include "dispatch/dispatch_tables.h"

namespace pom {

void InstanceDispatch::init(PFN_vkGetInstanceProcAddr gipa, VkInstance instance) {
#define POM_INIT(name, ...) name = reinterpret_cast<PFN_vk##name>(gipa(instance, "vk" #name));
  POM_INSTANCE_ENTRY_POINTS(POM_INIT)
  POM_INSTANCE_CALLED_FUNCTIONS(POM_INIT)
#undef POM_INIT
  GetInstanceProcAddr = gipa;
  GetDeviceProcAddr = reinterpret_cast<PFN_vkGetDeviceProcAddr>(gipa(instance, "vkGetDeviceProcAddr"));
}

void DeviceDispatch::init(PFN_vkGetDeviceProcAddr gdpa, VkDevice device) {
#define POM_INIT(name, ...) name = reinterpret_cast<PFN_vk##name>(gdpa(device, "vk" #name));
  POM_DEVICE_ENTRY_POINTS(POM_INIT)
  POM_DEVICE_CALLED_FUNCTIONS(POM_INIT)
#undef POM_INIT
#define POM_INIT_ALIAS(name, alias) \
  if (!name) name = reinterpret_cast<PFN_vk##name>(gdpa(device, alias));
  POM_DEVICE_ENTRY_POINT_ALIASES(POM_INIT_ALIAS)
#undef POM_INIT_ALIAS
  GetDeviceProcAddr = gdpa;
  init_command_dispatch(commands, gdpa, device);
}

}  // namespace pom
