// Compute helpers for tests that run stage kernels directly: a compute pipeline, and a
// kernel whose bindings are storage buffers (uniform buffers where `uniform` has the
// binding's bit) with a block of push-constant words.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu_context.h"

namespace pom::harness {

VkPipeline create_compute_pipeline(GpuContext& ctx, VkPipelineLayout layout, VkShaderModule module,
                                   const std::vector<uint32_t>& specialization = {});

// A kernel with buffers[i] at binding i of set 0 (a storage buffer, or a uniform buffer
// where bit i of `uniform` is set) and `push` as its push constants; `specialization`
// word i is constant_id i.
struct StorageKernel {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  std::vector<uint32_t> push;

  // Binds the kernel, pushes its constants and dispatches `groups` workgroups.
  void record(VkCommandBuffer cmd, uint32_t groups) const;
};

StorageKernel create_storage_kernel(GpuContext& ctx, VkDescriptorPool pool, const uint32_t* code, size_t code_bytes,
                                    const std::vector<VkBuffer>& buffers, std::vector<uint32_t> push,
                                    const std::vector<uint32_t>& specialization = {}, uint32_t uniform = 0);
template <size_t N>
StorageKernel create_storage_kernel(GpuContext& ctx, VkDescriptorPool pool, const uint32_t (&code)[N],
                                    const std::vector<VkBuffer>& buffers, std::vector<uint32_t> push,
                                    const std::vector<uint32_t>& specialization = {}, uint32_t uniform = 0) {
  return create_storage_kernel(ctx, pool, code, sizeof(code), buffers, std::move(push), specialization, uniform);
}

}  // namespace pom::harness
