// Per-instance, per-device and per-command-buffer state of the layer, and the
// thread-safe maps that find it: instances and devices by dispatch key (the loader's
// dispatch table pointer stored in the first word of every dispatchable handle),
// command buffers by handle.
#pragma once

#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <memory>
#include <mutex>
#include <shared_mutex>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "capture/command_recorder.h"
#include "capture/submit_tracker.h"
#include "dispatch/dispatch_tables.h"
#include "parallel/parallel_api_objects.h"
#include "tracking/object_tracker.h"

namespace pom {

namespace expansion {
class PomegranateDevice;
}

using DispatchKey = void*;

template <typename Handle>
DispatchKey dispatch_key(Handle handle) {
  return *reinterpret_cast<DispatchKey*>(handle);
}

struct InstanceState {
  VkInstance handle = VK_NULL_HANDLE;
  uint32_t api_version = VK_API_VERSION_1_0;  // as created (the layer may raise the app's)
  InstanceDispatch dispatch;
};

enum class RecordingState { initial, recording, executable, invalid };

struct MergedPassInfo;  // parallel/merged_pass.h

struct CommandBufferState {
  VkCommandBuffer handle = VK_NULL_HANDLE;
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBufferLevel level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  VkCommandBufferUsageFlags usage = 0;
  RecordingState state = RecordingState::initial;
  CommandRecorder recorder;
  // Set on the merged list of a parallel submit only: the contexts of its draws and the
  // sequencer's counts, for the statistics of the pass (parallel/merged_pass.h).
  std::shared_ptr<const MergedPassInfo> merged_pass;
};

// What vkCmdPushDescriptorSetWithTemplateKHR needs to know to copy its data.
struct DescriptorTemplateState {
  VkDescriptorUpdateTemplateType type = VK_DESCRIPTOR_UPDATE_TEMPLATE_TYPE_DESCRIPTOR_SET;
  VkPipelineBindPoint bind_point = VK_PIPELINE_BIND_POINT_GRAPHICS;  // push-descriptor templates only
  std::vector<VkDescriptorUpdateTemplateEntry> entries;
};

struct DeviceState {
  VkDevice handle = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device = VK_NULL_HANDLE;
  InstanceState* instance = nullptr;
  DeviceDispatch dispatch;
  PFN_vkSetDeviceLoaderData set_loader_data = nullptr;
  uint32_t api_version = VK_API_VERSION_1_0;  // min(instance, physical device)
  bool float64_enabled = false;               // shaderFloat64 (the layer enables it when it can)

  std::mutex queue_mutex;
  std::unordered_map<VkQueue, uint32_t> queue_families;  // queue -> family index

  std::mutex pool_mutex;
  std::unordered_map<VkCommandPool, std::unordered_set<VkCommandBuffer>> pool_buffers;

  std::shared_mutex template_mutex;
  std::unordered_map<VkDescriptorUpdateTemplate, DescriptorTemplateState> templates;

  // Pipeline layouts given a COMPUTE push-constant range (pomegranate mode).
  std::shared_mutex layout_mutex;
  std::unordered_set<VkPipelineLayout> compute_push_layouts;

  // The application's objects the Pomegranate executor needs to know (pomegranate mode).
  ObjectTracker objects;

  // The Pomegranate machine of this device, made at the first render pass the layer
  // renders (expansion/submit_expansion.h); shared_ptr so this header needs no definition.
  std::mutex pomegranate_mutex;
  std::shared_ptr<expansion::PomegranateDevice> pomegranate;
  bool pomegranate_failed = false;  // creation failed once: render passes go to the driver

  SubmitTracker submits;

  // VK_POMEGRANATE_parallel_api: enabled at vkCreateDevice (the name is not passed down),
  // and its barriers and semaphores, which exist only in the layer.
  bool parallel_api_enabled = false;
  ParallelApiObjects parallel_objects;
};

// Registries. Lookups return nullptr for unknown handles.
void register_instance(std::unique_ptr<InstanceState> state);
InstanceState* find_instance(DispatchKey key);
std::unique_ptr<InstanceState> unregister_instance(DispatchKey key);

void register_device(std::unique_ptr<DeviceState> state);
DeviceState* find_device(DispatchKey key);
std::unique_ptr<DeviceState> unregister_device(DispatchKey key);

void register_command_buffer(std::unique_ptr<CommandBufferState> state);
CommandBufferState* find_command_buffer(VkCommandBuffer cb);
void unregister_command_buffer(VkCommandBuffer cb);

}  // namespace pom
