// The Pomegranate machine of one device, as the layer's executor uses it: the runtime's
// device context (the next layer's functions), the shader translator, the application's
// graphics pipelines translated into compute stages (cached per pipeline; a fragment stage
// shared by the pipelines that translate to it), and fragment
// machines cached per render-pass size. Created on the first render pass the layer
// renders itself; all use is serialised by mutex() (one expansion at a time per device).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "expansion/compute_stage.h"
#include "expansion/query_results.h"
#include "expansion/vertex_shading.h"
#include "machine/fragment_machine.h"
#include "shader/translator.h"
#include "stats/render_statistics.h"
#include "tracking/tracked_objects.h"
#include "vulkan/device_context.h"

namespace pom {
struct DeviceState;
}

namespace pom::expansion {

// One app pipeline as compute stages, or why it cannot be.
struct TranslatedPipeline {
  std::string unsupported_reason;  // empty: usable
  std::shared_ptr<const GraphicsPipelineState> pipeline;  // keeps the cache key's address alive
  std::unique_ptr<VertexStage> vertex;
  // The translated fragment shader's compute stage, shared by every pipeline whose
  // translation and app layout are the same (PomegranateDevice::fragment_stage): draws of
  // different pipelines with the same stage can share a machine run.
  const ComputeStage* fragment = nullptr;
  shader::FragmentOutputLayout fragment_layout;
  records::VertexLayout vertex_layout;  // with the fragment shader's interpolation per slot
  uint32_t max_primitive_words = 0;     // largest packet this pipeline's draws produce
};

class PomegranateDevice {
 public:
  ~PomegranateDevice();
  VkResult init(DeviceState& device);

  std::mutex& mutex() { return mutex_; }
  // Written to POMEGRANATE_STATS when the device is destroyed.
  stats::RenderStatistics& statistics() { return statistics_; }
  gpu::DeviceContext& context() { return ctx_; }
  gpu::CommandRunner& runner() { return runner_; }
  // Writes the results of queries inside the passes the layer renders.
  QueryResultWriter& query_writer() { return query_writer_; }

  // Copies `size` bytes of `buffer` at `offset` to *out (the buffer needs TRANSFER_SRC,
  // which the layer adds to index and indirect buffers), after all earlier queue work.
  VkResult read_buffer(VkBuffer buffer, VkDeviceSize offset, VkDeviceSize size, std::vector<uint8_t>* out);

  // Slot `i` for a shaded draw call of a pass (vertex_shading.h; kept between passes, so
  // their buffers are allocated again only for larger draws).
  ShadedVertices* shaded_vertices(size_t i);

  // The fragment machine for a render-pass size (created on first use).
  VkResult machine_for(uint32_t width, uint32_t height, uint32_t max_primitive_words,
                       machine::FragmentMachine** out);

  // The pipeline's compute stages for a draw's vertex input (the pipeline's own, or
  // vkCmdSetVertexInputEXT's), cached per pipeline and input signature: the vertex
  // wrapper depends on bindings, input rates, formats and offsets, not on strides (a
  // runtime value). Failures are cached too. The fragment stage's layer set layout is
  // defined exactly as every fragment machine's, so the machines' sets can be bound with
  // it (Vulkan: identically defined set layouts are compatible). `anisotropic_samplers`:
  // which of the device's samplers filter anisotropically
  // (FragmentWrapperOptions::anisotropic_samplers), also part of the key.
  const TranslatedPipeline& translate(const std::shared_ptr<const GraphicsPipelineState>& pipeline,
                                      const shader::VertexInputState& input,
                                      shader::AnisotropicSamplers anisotropic_samplers);

 private:
  std::string build(const GraphicsPipelineState& pipeline, const shader::VertexInputState& input,
                    shader::AnisotropicSamplers anisotropic_samplers, VkDescriptorSetLayout layer_set_layout,
                    TranslatedPipeline* out);

  DeviceState* device_ = nullptr;
  std::mutex mutex_;
  shader::QuadOperations quad_operations_ = shader::QuadOperations::subgroup;
  gpu::DeviceContext ctx_;
  gpu::CommandRunner runner_;
  gpu::HostBuffer readback_;  // read_buffer()'s staging, grown on demand
  VkDescriptorSetLayout fragment_layer_set_layout_ = VK_NULL_HANDLE;
  shader::ShaderTranslator translator_;
  // The fragment shader a pipeline without one runs (compiled on first use): lavapipe
  // binds an empty one then, so fragments pass through depth, stencil and write masks
  // and colour attachments keep their contents.
  std::vector<uint32_t> empty_fragment_spirv_;
  stats::RenderStatistics statistics_;
  QueryResultWriter query_writer_;
  // Key: the pipeline, its vertex-input signature (vertex_input_signature()) and the
  // samplers' anisotropy.
  std::map<std::tuple<const GraphicsPipelineState*, std::vector<uint32_t>, shader::AnisotropicSamplers>,
           std::unique_ptr<TranslatedPipeline>>
      pipelines_;
  // Translated fragment stages by what defines them: the translated SPIR-V, the app's set
  // layouts (by their tracked definitions, kept alive here, so a handle the app re-uses
  // for another layout never matches) and push-constant bytes. Never evicted: one per
  // distinct fragment shader and layout of the application.
  struct FragmentStageKey {
    std::vector<uint32_t> spirv;
    std::vector<const DescriptorSetLayoutState*> set_layouts;
    uint32_t push_bytes = 0;
    bool operator<(const FragmentStageKey& o) const {
      return std::tie(push_bytes, set_layouts, spirv) < std::tie(o.push_bytes, o.set_layouts, o.spirv);
    }
  };
  struct SharedFragmentStage {
    ComputeStage stage;
    std::vector<std::shared_ptr<const DescriptorSetLayoutState>> set_layouts;  // the key's, alive
  };
  VkResult fragment_stage(const GraphicsPipelineState& pipeline, uint32_t push_bytes, VkDescriptorSetLayout layer_set_layout,
                          const std::vector<uint32_t>& spirv, const ComputeStage** out);
  std::map<FragmentStageKey, std::unique_ptr<SharedFragmentStage>> fragment_stages_;
  std::vector<std::unique_ptr<SharedFragmentStage>> unshared_fragment_stages_;  // untracked set layouts
  std::map<std::tuple<uint32_t, uint32_t, uint32_t>, std::unique_ptr<machine::FragmentMachine>> machines_;
  std::vector<std::unique_ptr<ShadedVertices>> shaded_vertices_;
};

}  // namespace pom::expansion
