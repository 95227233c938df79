// What the runtime's GPU stages need of a device, and the few objects they are built
// from: host-visible storage buffers, compute kernels whose bindings are storage buffers
// (or uniform buffers, for read-only tables), and a command buffer that is recorded,
// submitted and waited for.
//
// Every function returns the VkResult of the first call that failed (objects made so far
// are released by their destroy functions, which accept partly made objects).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "vulkan/device_functions.h"

namespace pom::gpu {

struct DeviceContext {
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
  VkPhysicalDeviceMemoryProperties memory{};
  float timestamp_period_ns = 1.0f;  // VkPhysicalDeviceLimits::timestampPeriod (kernel timing)
  DeviceFunctions vk;
  // Called for every command buffer the runtime allocates (a layer sets its loader data
  // there); may be empty.
  std::function<VkResult(VkCommandBuffer)> init_command_buffer;
};

// A buffer in host-visible, host-coherent memory, persistently mapped, zero-filled.
struct HostBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;
  uint32_t* words() const { return static_cast<uint32_t*>(mapped); }
};
VkResult create_host_buffer(const DeviceContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, HostBuffer* out);
void destroy_host_buffer(const DeviceContext& ctx, HostBuffer* buffer);
// Makes `buffer` hold at least `bytes` (a new, zero-filled buffer when it is smaller; the
// size at least doubles, so a run of similar requests allocates once).
VkResult ensure_host_buffer(const DeviceContext& ctx, VkDeviceSize bytes, VkBufferUsageFlags usage, HostBuffer* buffer);

// Binding b of a kernel's set is a uniform buffer when bit b of its uniform mask is set,
// else a storage buffer. A read-only table the lanes read at the same address belongs in
// a uniform buffer: llvmpipe loads a uniform-buffer word once for the whole vector where
// it runs every storage-buffer access as a loop over the lanes (lp_bld_nir_soa.c).
using UniformMask = uint32_t;
inline VkDescriptorType buffer_descriptor_type(UniformMask uniform, uint32_t binding) {
  return (uniform >> binding) & 1u ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

// A set layout of `count` buffers at bindings 0..count-1, COMPUTE stage.
VkResult create_storage_set_layout(const DeviceContext& ctx, uint32_t count, VkDescriptorSetLayout* out,
                                   UniformMask uniform = 0);
// Points binding i of `set` at buffers[i] (whole buffer).
void write_storage_descriptors(const DeviceContext& ctx, VkDescriptorSet set, const std::vector<VkBuffer>& buffers,
                               UniformMask uniform = 0);

// A compute pipeline whose set 0 bindings 0..binding_count-1 are buffers (`uniform`), with
// `push_words` words of push constants; one descriptor set from its own pool.
struct StorageKernel {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  uint32_t binding_count = 0;
  uint32_t push_words = 0;
  UniformMask uniform = 0;
};
// `code` null: the layout and set only, for a kernel whose pipelines are specialized per
// use (create_compute_pipeline with the kernel's layout, record_dispatch_indirect).
VkResult create_storage_kernel(const DeviceContext& ctx, const uint32_t* code, size_t code_bytes,
                               uint32_t binding_count, uint32_t push_words, StorageKernel* out,
                               UniformMask uniform = 0);
template <size_t N>
VkResult create_storage_kernel(const DeviceContext& ctx, const uint32_t (&code)[N], uint32_t binding_count,
                               uint32_t push_words, StorageKernel* out, UniformMask uniform = 0) {
  return create_storage_kernel(ctx, code, sizeof(code), binding_count, push_words, out, uniform);
}
// Points binding i at buffers[i] (whole buffer).
void bind_storage_buffers(const DeviceContext& ctx, const StorageKernel& kernel, const std::vector<VkBuffer>& buffers);
// Binds the kernel and its set, pushes `push` (kernel.push_words words) and dispatches.
void record_dispatch(const DeviceContext& ctx, VkCommandBuffer cmd, const StorageKernel& kernel,
                     const uint32_t* push, uint32_t groups_x, uint32_t groups_y = 1, uint32_t groups_z = 1);
// The same with one of the kernel's specialized pipelines.
void record_dispatch(const DeviceContext& ctx, VkCommandBuffer cmd, const StorageKernel& kernel, VkPipeline pipeline,
                     const uint32_t* push, uint32_t groups_x, uint32_t groups_y = 1, uint32_t groups_z = 1);
// Binds the kernel (`pipeline`: its own when null), its set and `push`, and dispatches the
// VkDispatchIndirectCommand at `offset` of `args`.
void record_dispatch_indirect(const DeviceContext& ctx, VkCommandBuffer cmd, const StorageKernel& kernel,
                              VkPipeline pipeline, const uint32_t* push, VkBuffer args, VkDeviceSize offset);
void destroy_storage_kernel(const DeviceContext& ctx, StorageKernel* kernel);

// A compute pipeline from SPIR-V with a given layout (entry point "main"), with
// specialization constants when `spec` is not null.
VkResult create_compute_pipeline(const DeviceContext& ctx, VkPipelineLayout layout, const uint32_t* code,
                                 size_t code_bytes, VkPipeline* out, const VkSpecializationInfo* spec = nullptr);

// Full barrier between compute dispatches (shader writes before shader reads/writes).
void record_compute_barrier(const DeviceContext& ctx, VkCommandBuffer cmd);
// Shader and transfer writes made visible to the host.
void record_host_barrier(const DeviceContext& ctx, VkCommandBuffer cmd);

// One command buffer of the runtime's own with a fence: begin() ... submit_and_wait().
class CommandRunner {
 public:
  VkResult create(const DeviceContext& ctx);
  void destroy();
  ~CommandRunner() { destroy(); }

  VkResult begin();
  VkCommandBuffer cmd() const { return cmd_; }
  // Ends, submits (with the given waits/signals, may be empty) and waits for completion.
  VkResult submit_and_wait(uint32_t wait_count = 0, const VkSemaphore* waits = nullptr,
                           const VkPipelineStageFlags* wait_stages = nullptr, uint32_t signal_count = 0,
                           const VkSemaphore* signals = nullptr);

 private:
  const DeviceContext* ctx_ = nullptr;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
};

}  // namespace pom::gpu
