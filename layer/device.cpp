// Device-level entry points other than command buffers and submission: device
// destruction, queues (the layer needs each queue's family), presents (the statistics
// number frames by them) and descriptor update templates (push descriptors with a
// template need their layout at record time).
#include <mutex>

#include "common/log.h"
#include "entry_points.h"
#include "expansion/pomegranate_device.h"
#include "layer_state.h"

namespace pom {
namespace {

DeviceState* device_of(VkDevice device) { return find_device(dispatch_key(device)); }

VKAPI_ATTR void VKAPI_CALL DestroyDevice(VkDevice device, const VkAllocationCallbacks* allocator) {
  if (!device) return;
  std::unique_ptr<DeviceState> state = unregister_device(dispatch_key(device));
  if (!state) return;
  {
    // The application must have waited for its work; destroy() waits for the layer's own.
    std::lock_guard<std::mutex> lock(state->submits.mutex());
    state->submits.destroy();
  }
  state->pomegranate.reset();  // its objects belong to the device
  {
    std::lock_guard<std::mutex> lock(state->pool_mutex);
    for (auto& pool : state->pool_buffers)
      for (VkCommandBuffer cb : pool.second) unregister_command_buffer(cb);
  }
  state->dispatch.DestroyDevice(device, allocator);
}

void remember_queue(DeviceState* state, VkQueue queue, uint32_t family) {
  if (!state || !queue) return;
  std::lock_guard<std::mutex> lock(state->queue_mutex);
  state->queue_families[queue] = family;
}

VKAPI_ATTR void VKAPI_CALL GetDeviceQueue(VkDevice device, uint32_t family, uint32_t index, VkQueue* queue) {
  DeviceState* state = device_of(device);
  state->dispatch.GetDeviceQueue(device, family, index, queue);
  remember_queue(state, *queue, family);
}

VKAPI_ATTR void VKAPI_CALL GetDeviceQueue2(VkDevice device, const VkDeviceQueueInfo2* info, VkQueue* queue) {
  DeviceState* state = device_of(device);
  state->dispatch.GetDeviceQueue2(device, info, queue);
  remember_queue(state, *queue, info->queueFamilyIndex);
}

VKAPI_ATTR VkResult VKAPI_CALL DeviceWaitIdle(VkDevice device) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.DeviceWaitIdle(device);
  if (r == VK_SUCCESS) {
    std::lock_guard<std::mutex> lock(state->submits.mutex());
    state->submits.recycle_idle(VK_NULL_HANDLE);
  }
  return r;
}

VKAPI_ATTR VkResult VKAPI_CALL QueueWaitIdle(VkQueue queue) {
  DeviceState* state = find_device(dispatch_key(queue));
  VkResult r = state->dispatch.QueueWaitIdle(queue);
  if (r == VK_SUCCESS) {
    std::lock_guard<std::mutex> lock(state->submits.mutex());
    state->submits.recycle_idle(queue);
  }
  return r;
}

// Pomegranate mode only: the statistics' `frame` of a pass is the presents before it.
VKAPI_ATTR VkResult VKAPI_CALL QueuePresentKHR(VkQueue queue, const VkPresentInfoKHR* info) {
  DeviceState* state = find_device(dispatch_key(queue));
  std::shared_ptr<expansion::PomegranateDevice> pd;
  {
    std::lock_guard<std::mutex> lock(state->pomegranate_mutex);
    pd = state->pomegranate;
  }
  if (pd) {
    // The machine's lock: submits on other queues record passes meanwhile.
    std::lock_guard<std::mutex> lock(pd->mutex());
    pd->statistics().next_frame();
  }
  return state->dispatch.QueuePresentKHR(queue, info);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateDescriptorUpdateTemplate(VkDevice device,
                                                              const VkDescriptorUpdateTemplateCreateInfo* info,
                                                              const VkAllocationCallbacks* allocator,
                                                              VkDescriptorUpdateTemplate* tmpl) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.CreateDescriptorUpdateTemplate(device, info, allocator, tmpl);
  if (r != VK_SUCCESS) return r;
  DescriptorTemplateState t;
  t.type = info->templateType;
  t.bind_point = info->pipelineBindPoint;
  t.entries.assign(info->pDescriptorUpdateEntries, info->pDescriptorUpdateEntries + info->descriptorUpdateEntryCount);
  std::unique_lock<std::shared_mutex> lock(state->template_mutex);
  state->templates[*tmpl] = std::move(t);
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyDescriptorUpdateTemplate(VkDevice device, VkDescriptorUpdateTemplate tmpl,
                                                           const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  {
    std::unique_lock<std::shared_mutex> lock(state->template_mutex);
    state->templates.erase(tmpl);
  }
  state->dispatch.DestroyDescriptorUpdateTemplate(device, tmpl, allocator);
}

}  // namespace

PFN_vkDestroyDevice const layer_DestroyDevice = &DestroyDevice;
PFN_vkGetDeviceQueue const layer_GetDeviceQueue = &GetDeviceQueue;
PFN_vkGetDeviceQueue2 const layer_GetDeviceQueue2 = &GetDeviceQueue2;
PFN_vkDeviceWaitIdle const layer_DeviceWaitIdle = &DeviceWaitIdle;
PFN_vkQueueWaitIdle const layer_QueueWaitIdle = &QueueWaitIdle;
PFN_vkQueuePresentKHR const layer_QueuePresentKHR = &QueuePresentKHR;
PFN_vkCreateDescriptorUpdateTemplate const layer_CreateDescriptorUpdateTemplate = &CreateDescriptorUpdateTemplate;
PFN_vkDestroyDescriptorUpdateTemplate const layer_DestroyDescriptorUpdateTemplate = &DestroyDescriptorUpdateTemplate;

}  // namespace pom
