// The vertex compute wrapper: GLSL generated per interface signature (the shader's
// interface plus the pipeline's vertex-input state) that pulls vertex attributes from the
// bound vertex buffers, sets the vertex builtins, calls the app's translated vertex shader
// and writes one post-transform vertex (records/vertex_layout.h) per invocation.
//
// Resources (all in descriptor set `layer_set`, after the app's sets):
//   binding 0   PomVertexDraw (std430, read-only storage buffer, layout below)
//   binding 1   index buffer as uint words (bind any buffer for non-indexed draws)
//   binding 2   output buffer as uint words: vertex i = invocation i, at
//               output_word_offset + i * stride; i = local_vertex + local_instance * vertex_count
//   binding 3+b vertex buffer bound at vertex-input binding b, as uint words (whole buffer;
//               the bind offset goes into binding_byte_offset[b], the stride into
//               binding_stride[b]: a runtime value, so one wrapper serves every stride,
//               static or dynamic)
// Dispatch ceil(vertex_count * instance_count / 64) workgroups of 64 invocations in x.
#pragma once

#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <string>
#include <vector>

#include "records/vertex_layout.h"
#include "shader/shader_interface.h"

namespace pom::shader {

inline constexpr uint32_t kVertexWrapperLocalSize = 64;
inline constexpr uint32_t kMaxVertexBindings = 32;

// Mirror of the GLSL PomVertexDraw block (std430).
struct VertexDrawParams {
  uint32_t vertex_count = 0;    // vertices (or indices) per instance
  uint32_t instance_count = 1;
  uint32_t first_vertex = 0;    // non-indexed draws
  int32_t vertex_offset = 0;    // indexed draws
  uint32_t first_instance = 0;
  uint32_t draw_index = 0;      // gl_DrawID
  uint32_t index_size = 0;      // 0 = non-indexed, else 1, 2 or 4 bytes
  uint32_t index_byte_offset = 0;  // bind offset + firstIndex * index_size
  uint32_t primitive_restart = 0;  // 1: all-ones indices produce no vertex
  uint32_t output_word_offset = 0;
  uint32_t reserved[2] = {};
  uint32_t binding_byte_offset[kMaxVertexBindings] = {};
  uint32_t binding_stride[kMaxVertexBindings] = {};
};
static_assert(sizeof(VertexDrawParams) == 48 + 8 * kMaxVertexBindings, "std430 mirror");

struct VertexInputState {
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
};

struct VertexWrapper {
  std::string glsl;
  std::vector<std::string> imported_variables;
  records::VertexLayout layout;  // interpolation left smooth: see fragment reflection
};

// Builds the wrapper; false with an "unsupported: ..." reason when the input state or
// interface cannot be served.
bool generate_vertex_wrapper(const ShaderInterface& iface, const VertexInputState& input, uint32_t layer_set,
                             VertexWrapper* out, std::string* why);

}  // namespace pom::shader
