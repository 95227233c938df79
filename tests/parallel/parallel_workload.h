// Parallel-API workloads for the layer's VK_POMEGRANATE_parallel_api: a script per
// context (draws, barriers, semaphore P/V), recorded into one command buffer per context
// and submitted as parallel contexts through the layer; and the serial reference, the
// same draws in an order the constraints imply, recorded into one command buffer and
// submitted normally (natively, without the layer, for the truth). Draws are rectangles
// of a context's own vertex buffer with an opaque (depth-tested and written) or a
// transparent (depth-tested, blended over) pipeline, so a wrong order or a context's
// state missing at its draw changes the picture.
#pragma once

#include <vulkan/vulkan.h>
#include <vulkan/vk_pomegranate_parallel_api.h>

#include <cstdint>
#include <vector>

#include "scene_common.h"

namespace pom::paralleltest {

using namespace pom::harness;
using namespace pom::scenes;

struct Step {
  // next_pass: the context's render pass instance ends and its next begins (loading the
  // attachments), recorded as vkCmdEndRenderPass + vkCmdBeginRenderPass.
  enum Kind { draw, barrier, semaphore_p, semaphore_v, next_pass };
  Kind kind = draw;
  uint32_t index = 0;  // the context's draw, or the barrier / semaphore
};

struct DrawSpec {
  bool transparent = false;
};

struct ContextScript {
  std::vector<DrawSpec> draws;
  std::vector<Step> steps;
  bool render_pass = true;  // false: the steps are recorded without a render pass instance
};

struct DrawRef {
  uint32_t context = 0;
  uint32_t draw = 0;
};

struct ParallelWorkload {
  std::vector<uint32_t> barrier_counts;
  std::vector<uint32_t> semaphore_initial;
  std::vector<ContextScript> contexts;
  std::vector<DrawRef> serial_order;  // the reference's order
  // Positions in serial_order where the reference ends its render pass instance and
  // begins the next (which loads the attachments).
  std::vector<size_t> serial_pass_breaks;
};

// The paper's Figure 4 for `contexts` contexts: a barrier, each context's opaque draws,
// a barrier, the transparent draws in context order passed on by a chain of semaphores
// (P before, V after), a final barrier.
ParallelWorkload figure4_workload(uint32_t contexts);
// The same in two render pass instances per context: the opaque draws in the first, the
// transparent ones in the second, which loads what the first stored.
ParallelWorkload figure4_two_passes_workload(uint32_t contexts);

// The extension's functions, from vkGetDeviceProcAddr (null when not enabled).
struct ParallelApiFunctions {
  PFN_vkCreateGraphicsBarrierPOM create_barrier = nullptr;
  PFN_vkDestroyGraphicsBarrierPOM destroy_barrier = nullptr;
  PFN_vkCreateGraphicsSemaphorePOM create_semaphore = nullptr;
  PFN_vkDestroyGraphicsSemaphorePOM destroy_semaphore = nullptr;
  PFN_vkCmdGraphicsBarrierPOM cmd_barrier = nullptr;
  PFN_vkCmdGraphicsSemaphorePPOM cmd_p = nullptr;
  PFN_vkCmdGraphicsSemaphoreVPOM cmd_v = nullptr;
  static ParallelApiFunctions load(VkDevice device);
  bool complete() const;
};

// The target, pipelines, vertex buffers and parallel API objects of one workload on one
// context (objects are destroyed with the context). The semaphores are named "sem<i>".
struct WorkloadObjects {
  RenderTarget target;
  VkPipeline opaque = VK_NULL_HANDLE;
  VkPipeline transparent = VK_NULL_HANDLE;
  VkRenderPass load_pass = VK_NULL_HANDLE;  // compatible with target's, loading its attachments
  std::vector<Buffer> vertex_buffers;  // per context
  ParallelApiFunctions functions;      // empty on a native context
  std::vector<VkGraphicsBarrierPOM> barriers;
  std::vector<VkGraphicsSemaphorePOM> semaphores;
};
WorkloadObjects create_workload_objects(GpuContext& ctx, const ParallelWorkload& workload);

enum class SubmitCall { queue_submit, queue_submit2 };

// Records one command buffer per context and submits them as parallel contexts with a
// fence; waits when the submit succeeds. Returns the submit's result. `fence_out`, if
// given, receives the fence's status right after a failed submit.
VkResult submit_parallel(GpuContext& ctx, const WorkloadObjects& objects, const ParallelWorkload& workload,
                         SubmitCall call = SubmitCall::queue_submit, VkResult* fence_status_after_failure = nullptr);

// Records the reference order into one command buffer and submits it normally.
void submit_serial_reference(GpuContext& ctx, const WorkloadObjects& objects, const ParallelWorkload& workload);

// The whole reference rendering on a fresh context with `options`.
SceneOutput render_serial_reference(const ParallelWorkload& workload, const ContextOptions& options);

ContextOptions layer_with_parallel_api(bool validation = false);

}  // namespace pom::paralleltest
