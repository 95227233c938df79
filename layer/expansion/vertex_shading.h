// Vertex shading of one draw on the GPU: the app's vertex shader, translated into a
// compute shader with vertex pulling (runtime/shader/vertex_wrapper.h), dispatched over
// every (index position or vertex, instance) of the draw against the app's own vertex
// buffers, descriptor sets and push constants; the post-transform vertices
// (records/vertex_layout.h) land in a host-visible buffer for the CPU geometry stage.
// Indexed draws also bring their index range to the host (primitive restart is decided
// there). A draw's results live in a ShadedVertices, so that the draws of a pass are
// recorded into one command buffer and shaded in one submit (record), where every submit
// costs lavapipe a thread hand-off; shade() is one draw in one submit.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "expansion/compute_stage.h"
#include "records/vertex_layout.h"
#include "shader/vertex_wrapper.h"
#include "vulkan/device_context.h"

namespace pom::expansion {

struct VertexBufferBinding {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  uint32_t stride = 0;  // the draw's stride (the pipeline's, or dynamic state)
};

struct VertexDraw {
  AppResources app;
  std::vector<VertexBufferBinding> vertex_buffers;  // indexed by binding number
  bool indexed = false;
  VkBuffer index_buffer = VK_NULL_HANDLE;
  VkDeviceSize index_offset = 0;
  VkIndexType index_type = VK_INDEX_TYPE_UINT16;
  uint32_t count = 0;  // vertexCount or indexCount
  uint32_t instance_count = 1;
  uint32_t first = 0;  // firstVertex or firstIndex
  int32_t vertex_offset = 0;
  uint32_t first_instance = 0;
  uint32_t draw_index = 0;
  bool primitive_restart = false;
};

// One shaded draw call's buffers and descriptor set (host-visible, grown on demand, so a
// slot reused for later passes allocates again only for a larger draw).
class ShadedVertices {
 public:
  ShadedVertices() = default;
  ShadedVertices(const ShadedVertices&) = delete;
  ShadedVertices& operator=(const ShadedVertices&) = delete;
  ~ShadedVertices() { destroy(); }
  void destroy();

  // After the submit of VertexStage::record: count * instance_count vertices (vertex i =
  // local vertex + local instance * count) and the draw's index range (indexed draws).
  const float* vertices() const { return static_cast<const float*>(output_.mapped); }
  const void* indices() const { return indices_.mapped; }

 private:
  friend class VertexStage;
  const gpu::DeviceContext* ctx_ = nullptr;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  uint32_t pool_bindings_ = 0;  // storage descriptors the pool holds
  gpu::HostBuffer params_, output_, indices_;
};

// The translated vertex stage of one app pipeline, with the layer set layout the wrapper
// declares (draw parameters, indices, output, one storage buffer per vertex binding).
class VertexStage {
 public:
  VkResult create(const gpu::DeviceContext& ctx, const std::vector<uint32_t>& spirv,
                  const std::vector<VkDescriptorSetLayout>& app_set_layouts, uint32_t app_push_bytes,
                  const shader::VertexInputState& input, const records::VertexLayout& layout);
  void destroy();
  ~VertexStage() { destroy(); }

  const records::VertexLayout& layout() const { return layout_; }

  // Records the shading of `draw` into `cmd` with `out`'s buffers (out's earlier results
  // are overwritten when the command buffer runs); the caller ends the command buffer
  // with a barrier to the host (gpu::record_host_barrier) and submits it. Nothing is
  // recorded for a draw of no vertices.
  VkResult record(VkCommandBuffer cmd, const VertexDraw& draw, ShadedVertices* out);
  // Shades `draw` in a submit of its own; on success `vertices()` and `indices()` hold
  // its results (as ShadedVertices').
  VkResult shade(gpu::CommandRunner& runner, const VertexDraw& draw);
  const float* vertices() const { return own_.vertices(); }
  const void* indices() const { return own_.indices(); }

 private:
  const gpu::DeviceContext* ctx_ = nullptr;
  ComputeStage stage_;
  VkDescriptorSetLayout layer_layout_ = VK_NULL_HANDLE;
  uint32_t binding_slots_ = 0;  // vertex-input binding numbers 0..binding_slots_-1
  records::VertexLayout layout_;
  ShadedVertices own_;  // shade()'s
};

}  // namespace pom::expansion
