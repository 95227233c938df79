// Application command buffers: their handles are the driver's (allocated down the chain,
// so the loader's dispatch works as usual), but nothing is ever recorded into them. Every
// vkCmd* call is captured into the command buffer's CommandRecorder instead, and replayed
// into a command buffer of the layer at submit (queue_submit.cpp).
#include <mutex>

#include "common/log.h"
#include "entry_points.h"
#include "layer_state.h"

namespace pom {

CommandRecorder* recorder_for(VkCommandBuffer cb, const char* command) {
  CommandBufferState* state = find_command_buffer(cb);
  if (!state) {
    log_once(LogLevel::error, std::string("unknown-cb:") + command,
             "%s on a command buffer the layer did not see allocated; the command is dropped", command);
    return nullptr;
  }
  if (state->state != RecordingState::recording) {
    log_once(LogLevel::error, std::string("not-recording:") + command,
             "%s on a command buffer that is not recording; the command is dropped", command);
    return nullptr;
  }
  return &state->recorder;
}

namespace {

DeviceState* device_of(VkDevice device) { return find_device(dispatch_key(device)); }

void forget_buffers(DeviceState* state, VkCommandPool pool, uint32_t count, const VkCommandBuffer* cbs) {
  std::lock_guard<std::mutex> lock(state->pool_mutex);
  auto& owned = state->pool_buffers[pool];
  for (uint32_t i = 0; i < count; ++i) {
    if (!cbs[i]) continue;
    owned.erase(cbs[i]);
    unregister_command_buffer(cbs[i]);
  }
}

VKAPI_ATTR VkResult VKAPI_CALL AllocateCommandBuffers(VkDevice device, const VkCommandBufferAllocateInfo* info,
                                                      VkCommandBuffer* cbs) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.AllocateCommandBuffers(device, info, cbs);
  if (r != VK_SUCCESS) return r;
  std::lock_guard<std::mutex> lock(state->pool_mutex);
  auto& owned = state->pool_buffers[info->commandPool];
  for (uint32_t i = 0; i < info->commandBufferCount; ++i) {
    auto cb = std::make_unique<CommandBufferState>();
    cb->handle = cbs[i];
    cb->pool = info->commandPool;
    cb->level = info->level;
    owned.insert(cbs[i]);
    register_command_buffer(std::move(cb));
  }
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL FreeCommandBuffers(VkDevice device, VkCommandPool pool, uint32_t count,
                                              const VkCommandBuffer* cbs) {
  DeviceState* state = device_of(device);
  forget_buffers(state, pool, count, cbs);
  state->dispatch.FreeCommandBuffers(device, pool, count, cbs);
}

VKAPI_ATTR void VKAPI_CALL DestroyCommandPool(VkDevice device, VkCommandPool pool,
                                              const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  if (pool != VK_NULL_HANDLE) {
    std::lock_guard<std::mutex> lock(state->pool_mutex);
    auto it = state->pool_buffers.find(pool);
    if (it != state->pool_buffers.end()) {
      for (VkCommandBuffer cb : it->second) unregister_command_buffer(cb);
      state->pool_buffers.erase(it);
    }
  }
  state->dispatch.DestroyCommandPool(device, pool, allocator);
}

// Applies `fn` to the state of every command buffer allocated from `pool`.
template <typename Fn>
void for_each_in_pool(DeviceState* state, VkCommandPool pool, Fn fn) {
  std::lock_guard<std::mutex> lock(state->pool_mutex);
  auto it = state->pool_buffers.find(pool);
  if (it == state->pool_buffers.end()) return;
  for (VkCommandBuffer cb : it->second)
    if (CommandBufferState* s = find_command_buffer(cb)) fn(*s);
}

VKAPI_ATTR VkResult VKAPI_CALL ResetCommandPool(VkDevice device, VkCommandPool pool, VkCommandPoolResetFlags flags) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.ResetCommandPool(device, pool, flags);
  if (r != VK_SUCCESS) return r;
  for_each_in_pool(state, pool, [flags](CommandBufferState& s) {
    s.recorder.reset();
    if (flags & VK_COMMAND_POOL_RESET_RELEASE_RESOURCES_BIT) s.recorder.release_memory();
    s.state = RecordingState::initial;
  });
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL TrimCommandPool(VkDevice device, VkCommandPool pool, VkCommandPoolTrimFlags flags) {
  DeviceState* state = device_of(device);
  // Memory of command buffers that hold no commands goes back to the system.
  for_each_in_pool(state, pool, [](CommandBufferState& s) {
    if (s.state == RecordingState::initial || s.state == RecordingState::invalid) {
      s.recorder.reset();
      s.recorder.release_memory();
    }
  });
  state->dispatch.TrimCommandPool(device, pool, flags);
}

VKAPI_ATTR VkResult VKAPI_CALL BeginCommandBuffer(VkCommandBuffer cb, const VkCommandBufferBeginInfo* info) {
  CommandBufferState* s = find_command_buffer(cb);
  if (!s) {
    POM_LOG_ERROR("vkBeginCommandBuffer on a command buffer the layer did not see allocated");
    return VK_ERROR_UNKNOWN;
  }
  s->recorder.reset();  // an implicit reset, as the pool's RESET_COMMAND_BUFFER flag allows
  s->usage = info->flags;
  s->state = RecordingState::recording;
  return VK_SUCCESS;
}

VKAPI_ATTR VkResult VKAPI_CALL EndCommandBuffer(VkCommandBuffer cb) {
  CommandBufferState* s = find_command_buffer(cb);
  if (!s || s->state != RecordingState::recording) {
    POM_LOG_ERROR("vkEndCommandBuffer on a command buffer that is not recording");
    return VK_ERROR_UNKNOWN;
  }
  VkResult error = s->recorder.error();
  s->state = error == VK_SUCCESS ? RecordingState::executable : RecordingState::invalid;
  if (error != VK_SUCCESS) POM_LOG_ERROR("recording failed (%d): vkEndCommandBuffer returns the error", error);
  return error;
}

VKAPI_ATTR VkResult VKAPI_CALL ResetCommandBuffer(VkCommandBuffer cb, VkCommandBufferResetFlags flags) {
  CommandBufferState* s = find_command_buffer(cb);
  if (!s) return VK_ERROR_UNKNOWN;
  s->recorder.reset();
  if (flags & VK_COMMAND_BUFFER_RESET_RELEASE_RESOURCES_BIT) s->recorder.release_memory();
  s->state = RecordingState::initial;
  return VK_SUCCESS;
}

}  // namespace

PFN_vkAllocateCommandBuffers const layer_AllocateCommandBuffers = &AllocateCommandBuffers;
PFN_vkFreeCommandBuffers const layer_FreeCommandBuffers = &FreeCommandBuffers;
PFN_vkDestroyCommandPool const layer_DestroyCommandPool = &DestroyCommandPool;
PFN_vkResetCommandPool const layer_ResetCommandPool = &ResetCommandPool;
PFN_vkTrimCommandPool const layer_TrimCommandPool = &TrimCommandPool;
PFN_vkBeginCommandBuffer const layer_BeginCommandBuffer = &BeginCommandBuffer;
PFN_vkEndCommandBuffer const layer_EndCommandBuffer = &EndCommandBuffer;
PFN_vkResetCommandBuffer const layer_ResetCommandBuffer = &ResetCommandBuffer;

}  // namespace pom
