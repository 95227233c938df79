// Vertex-attribute formats the vertex wrapper can pull, and the GLSL that converts one
// attribute exactly as lavapipe's vertex fetch (gallivm) does: normalized integers are
// float(x) * (float)(1.0 / (2^bits - 1)) (or 2^(bits-1) - 1 for SNORM, not clamped),
// half floats are widened exactly, missing components read as (0, 0, 0, 1).
#pragma once

#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <string>

#include "shader/shader_interface.h"

namespace pom::shader {

struct VertexFormatInfo {
  uint32_t size_bytes = 0;
  ScalarKind kind = ScalarKind::f32;  // what the fetch produces: vec4, ivec4 or uvec4
};

// False for formats the wrapper cannot pull (the caller reports "unsupported").
bool vertex_format_info(VkFormat format, VertexFormatInfo* info);

// GLSL expression of type vec4/ivec4/uvec4 fetching the attribute. `load` names a GLSL
// function uint(uint byte_address) reading one little-endian word at any byte address;
// `address` is a GLSL expression for the attribute's first byte.
std::string vertex_fetch_expression(VkFormat format, const std::string& load, const std::string& address);

// The float bits of (float)(1.0 / divisor), spelled as a GLSL constant.
std::string glsl_reciprocal_constant(double divisor);

}  // namespace pom::shader
