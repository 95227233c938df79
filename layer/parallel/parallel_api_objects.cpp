// The entry points that create and destroy graphics barriers and semaphores
// (parallel_api_objects.h). The vkCmd* functions of the extension are captured by the
// generated capture_Cmd*POM functions (layer/codegen/gen_commands.py, LAYER_ONLY_COMMANDS).
#include "parallel/parallel_api_objects.h"

#include <cinttypes>
#include <cstdio>
#include <memory>

#include "common/log.h"
#include "entry_points.h"
#include "layer_state.h"

namespace pom {
namespace {

std::string describe(const char* kind, uint64_t handle, const GraphicsSyncObjectState* state) {
  char text[64];
  std::snprintf(text, sizeof text, "%s 0x%" PRIx64, kind, handle);
  std::string out = text;
  if (state && !state->name.empty()) out += " '" + state->name + "'";
  return out;
}

template <typename Handle>
uint64_t handle_value(Handle handle) {
  return static_cast<uint64_t>(reinterpret_cast<uintptr_t>(handle));
}

DeviceState* device_of(VkDevice device) { return find_device(dispatch_key(device)); }

// The state of a new object; its address is its handle, unique while it lives.
template <typename Handle>
VkResult create_object(HandleMap<Handle, GraphicsSyncObjectState>& map, uint32_t count, const char* name,
                       Handle* out) {
  auto state = std::make_shared<GraphicsSyncObjectState>();
  state->count = count;
  if (name) state->name = name;
  *out = reinterpret_cast<Handle>(state.get());
  map.insert(*out, std::move(state));
  return VK_SUCCESS;
}

VKAPI_ATTR VkResult VKAPI_CALL CreateGraphicsBarrierPOM(VkDevice device, const VkGraphicsBarrierCreateInfoPOM* info,
                                                        const VkAllocationCallbacks* /*allocator*/,
                                                        VkGraphicsBarrierPOM* barrier) {
  DeviceState* state = device_of(device);
  if (!state || !info || !barrier) return VK_ERROR_INITIALIZATION_FAILED;
  if (info->count == 0) {
    // glBarrierCreate needs at least one participant; no context could ever pass it.
    POM_LOG_ERROR("vkCreateGraphicsBarrierPOM: count must be at least 1");
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  return create_object(state->parallel_objects.barriers, info->count, info->pName, barrier);
}

VKAPI_ATTR void VKAPI_CALL DestroyGraphicsBarrierPOM(VkDevice device, VkGraphicsBarrierPOM barrier,
                                                     const VkAllocationCallbacks* /*allocator*/) {
  if (DeviceState* state = device_of(device)) state->parallel_objects.barriers.erase(barrier);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateGraphicsSemaphorePOM(VkDevice device,
                                                          const VkGraphicsSemaphoreCreateInfoPOM* info,
                                                          const VkAllocationCallbacks* /*allocator*/,
                                                          VkGraphicsSemaphorePOM* semaphore) {
  DeviceState* state = device_of(device);
  if (!state || !info || !semaphore) return VK_ERROR_INITIALIZATION_FAILED;
  return create_object(state->parallel_objects.semaphores, info->initialCount, info->pName, semaphore);
}

VKAPI_ATTR void VKAPI_CALL DestroyGraphicsSemaphorePOM(VkDevice device, VkGraphicsSemaphorePOM semaphore,
                                                       const VkAllocationCallbacks* /*allocator*/) {
  if (DeviceState* state = device_of(device)) state->parallel_objects.semaphores.erase(semaphore);
}

}  // namespace

std::string describe_graphics_barrier(VkGraphicsBarrierPOM handle, const GraphicsSyncObjectState* state) {
  return describe("barrier", handle_value(handle), state);
}

std::string describe_graphics_semaphore(VkGraphicsSemaphorePOM handle, const GraphicsSyncObjectState* state) {
  return describe("semaphore", handle_value(handle), state);
}

PFN_vkCreateGraphicsBarrierPOM const layer_CreateGraphicsBarrierPOM = &CreateGraphicsBarrierPOM;
PFN_vkDestroyGraphicsBarrierPOM const layer_DestroyGraphicsBarrierPOM = &DestroyGraphicsBarrierPOM;
PFN_vkCreateGraphicsSemaphorePOM const layer_CreateGraphicsSemaphorePOM = &CreateGraphicsSemaphorePOM;
PFN_vkDestroyGraphicsSemaphorePOM const layer_DestroyGraphicsSemaphorePOM = &DestroyGraphicsSemaphorePOM;
PFN_vkCmdGraphicsBarrierPOM const layer_CmdGraphicsBarrierPOM = &capture_CmdGraphicsBarrierPOM;
PFN_vkCmdGraphicsSemaphorePPOM const layer_CmdGraphicsSemaphorePPOM = &capture_CmdGraphicsSemaphorePPOM;
PFN_vkCmdGraphicsSemaphoreVPOM const layer_CmdGraphicsSemaphoreVPOM = &capture_CmdGraphicsSemaphoreVPOM;

}  // namespace pom
