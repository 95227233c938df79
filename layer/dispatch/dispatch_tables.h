// Dispatch tables: the next layer's (or driver's) functions, per instance and per device,
// generated from the entry point lists.
#pragma once

#include <vulkan/vulkan.h>

#include "commands.gen.h"
#include "dispatch/entry_points.h"

namespace pom {

struct InstanceDispatch {
#define POM_MEMBER(name, ...) PFN_vk##name name = nullptr;
  POM_INSTANCE_ENTRY_POINTS(POM_MEMBER)
  POM_INSTANCE_CALLED_FUNCTIONS(POM_MEMBER)
#undef POM_MEMBER
  PFN_vkGetDeviceProcAddr GetDeviceProcAddr = nullptr;

  void init(PFN_vkGetInstanceProcAddr gipa, VkInstance instance);
};

struct DeviceDispatch {
#define POM_MEMBER(name, ...) PFN_vk##name name = nullptr;
  POM_DEVICE_ENTRY_POINTS(POM_MEMBER)
  POM_DEVICE_CALLED_FUNCTIONS(POM_MEMBER)
#undef POM_MEMBER
  CommandDispatch commands;

  void init(PFN_vkGetDeviceProcAddr gdpa, VkDevice device);
};

}  // namespace pom
