// What one submit batch executes, decided before anything of a vkQueueSubmit is handed
// to the driver: the application's command buffers as they are (executed one after
// another, their parallel API commands resolved as one serial program), or, for a batch
// that carries VkParallelContextsSubmitInfoPOM, one merged command list that interleaves
// its contexts in an order the sequencer chose (merged_pass.h). Also the batch's pNext
// chain without the layer's structure, which no layer below knows.
//
// Errors (docs/parallel-api.md), each with one log line saying why:
//  - VK_ERROR_UNKNOWN: a command buffer that is not an executable primary; a program
//    that can never make progress (a P without a V that could release it, a barrier that
//    too few contexts reach), the log naming the contexts and the objects; a parallel API
//    command naming a destroyed object;
//  - VK_ERROR_FEATURE_NOT_PRESENT: contexts outside the supported shape (merged_pass.h),
//    or a structure before the layer's in the pNext chain that the layer cannot copy;
//  - VK_ERROR_OUT_OF_HOST_MEMORY.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <vector>

namespace pom {

struct DeviceState;
struct CommandBufferState;

struct PreparedBatch {
  std::vector<const CommandBufferState*> execute;  // replayed in this order
  std::vector<CommandBufferState*> submitted;      // the application's, marked submitted after execution
  std::unique_ptr<CommandBufferState> merged;      // owns the merged list of a parallel batch
  const void* driver_pnext = nullptr;              // the chain without VkParallelContextsSubmitInfoPOM
  std::vector<std::unique_ptr<unsigned char[]>> pnext_copies;  // copies of structures relinked around it
};

// Prepares batch `batch` (for log lines) made of `command_buffers` with chain `pnext`.
VkResult prepare_batch(DeviceState& device, uint32_t batch, const std::vector<VkCommandBuffer>& command_buffers,
                       const void* pnext, PreparedBatch* out);

}  // namespace pom
