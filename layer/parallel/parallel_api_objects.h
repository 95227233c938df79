// The layer-side objects of VK_POMEGRANATE_parallel_api: graphics barriers and graphics
// semaphores exist only in the layer (the driver never sees them), so their handles are
// the addresses of their states here, and they are found again by handle when a submit
// resolves the commands that name them.
#pragma once

#include <vulkan/vulkan.h>
#include <vulkan/vk_pomegranate_parallel_api.h>

#include <cstdint>
#include <string>

#include "tracking/object_tracker.h"

namespace pom {

struct GraphicsSyncObjectState {
  uint32_t count = 0;  // a barrier's participant count, a semaphore's initial count
  std::string name;    // the application's pName, or empty
};

struct ParallelApiObjects {
  HandleMap<VkGraphicsBarrierPOM, GraphicsSyncObjectState> barriers;
  HandleMap<VkGraphicsSemaphorePOM, GraphicsSyncObjectState> semaphores;
};

// "barrier 0x1234 'opaque done'" / "semaphore 0x5678": how log lines name an object.
std::string describe_graphics_barrier(VkGraphicsBarrierPOM handle, const GraphicsSyncObjectState* state);
std::string describe_graphics_semaphore(VkGraphicsSemaphorePOM handle, const GraphicsSyncObjectState* state);

}  // namespace pom
