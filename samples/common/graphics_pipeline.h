// Graphics pipelines inside the subset the Pomegranate layer renders itself: vertex +
// fragment stages, triangle list/strip/fan without primitive restart, fill mode, no
// culling or depth bias, one viewport and scissor (both dynamic, the only dynamic
// states), blending off or SRC_ALPHA / ONE_MINUS_SRC_ALPHA / ADD for colour and alpha,
// write mask RGBA, depth test optional, no stencil.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pom::samples {

struct ShaderCode {
  const uint32_t* words = nullptr;
  size_t bytes = 0;
};

// SPIR-V arrays from pomegranate_compile_shaders() headers.
template <size_t N>
ShaderCode shader_code(const uint32_t (&words)[N]) {
  return ShaderCode{words, sizeof(words)};
}

enum class Blending { Opaque, Alpha };

struct GraphicsPipelineDescription {
  ShaderCode vertex, fragment;
  uint32_t vertex_stride = 0;  // one binding (0), per-vertex rate
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  Blending blending = Blending::Opaque;
  bool depth_test = false;
  bool depth_write = false;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkRenderPass render_pass = VK_NULL_HANDLE;
};

VkPipeline create_graphics_pipeline(VkDevice device, const GraphicsPipelineDescription& description);

// A pipeline layout of `set_layouts` and one push-constant range (none when size is 0).
VkPipelineLayout create_pipeline_layout(VkDevice device, const std::vector<VkDescriptorSetLayout>& set_layouts,
                                        VkShaderStageFlags push_stages = 0, uint32_t push_size = 0);

}  // namespace pom::samples
