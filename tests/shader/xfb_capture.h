// Native reference for vertex translation: the app's vertex shader with transform-feedback
// decorations added (Offset = the word the post-transform layout gives each output), drawn
// as points with rasterizer discard on lavapipe, capturing every vertex in draw order.
#pragma once

#include <cstdint>
#include <vector>

#include "records/vertex_layout.h"
#include "shader/vertex_wrapper.h"
#include "shader_gpu.h"

namespace pom::shader_test {

struct VertexDraw {
  uint32_t vertex_count = 0;
  uint32_t instance_count = 1;
  uint32_t first_vertex = 0;
  int32_t vertex_offset = 0;
  uint32_t first_instance = 0;
  std::vector<uint32_t> indices;  // empty: non-indexed
  VkIndexType index_type = VK_INDEX_TYPE_UINT32;
};

// The app's resources for a draw: its set-0 layout and set (binding set 0 with these
// dynamic offsets) and push constants. Layouts carry VERTEX | COMPUTE stage bits, as the
// layer patches them; the native and translated pipelines are built from the same ones.
struct AppResources {
  std::vector<VkDescriptorSetLayout> set_layouts;  // empty or one (set 0)
  VkDescriptorSet set = VK_NULL_HANDLE;
  std::vector<uint32_t> dynamic_offsets;
  std::vector<VkPushConstantRange> push_ranges;  // empty or one
  std::vector<uint8_t> push_constants;
  VkPipelineLayout native_layout = VK_NULL_HANDLE;  // made by capture_native when null
};

// Words of the layout the capture fills (the rest of each vertex is zero in both runs).
std::vector<bool> captured_words(const std::vector<uint32_t>& vertex_spirv, const records::VertexLayout& layout);

// Adds Xfb decorations to a vertex module so that each output lands at its layout word.
std::vector<uint32_t> add_transform_feedback(const std::vector<uint32_t>& spirv, const records::VertexLayout& layout);

// Native capture: layout.stride() words per vertex, vertex_count * instance_count vertices.
std::vector<uint32_t> capture_native(ShaderGpu& gpu, const std::vector<uint32_t>& vertex_spirv,
                                     const records::VertexLayout& layout, const pom::shader::VertexInputState& input,
                                     const std::vector<std::vector<uint8_t>>& vertex_buffers, const VertexDraw& draw,
                                     const AppResources& app);

// Translated run: the compute shader from the translator, same inputs.
std::vector<uint32_t> run_translated(ShaderGpu& gpu, const std::vector<uint32_t>& compute_spirv,
                                     const records::VertexLayout& layout, const pom::shader::VertexInputState& input,
                                     const std::vector<std::vector<uint8_t>>& vertex_buffers, const VertexDraw& draw,
                                     const AppResources& app);

}  // namespace pom::shader_test
