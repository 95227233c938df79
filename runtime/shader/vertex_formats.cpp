// Vertex fetch conversions (see vertex_formats.h).
#include "shader/vertex_formats.h"

#include <cstring>
#include <cstdio>

namespace pom::shader {

bool vertex_format_info(VkFormat format, VertexFormatInfo* info) {
  switch (format) {
    case VK_FORMAT_R32_SFLOAT: *info = {4, ScalarKind::f32}; return true;
    case VK_FORMAT_R32G32_SFLOAT: *info = {8, ScalarKind::f32}; return true;
    case VK_FORMAT_R32G32B32_SFLOAT: *info = {12, ScalarKind::f32}; return true;
    case VK_FORMAT_R32G32B32A32_SFLOAT: *info = {16, ScalarKind::f32}; return true;
    case VK_FORMAT_R32_SINT: *info = {4, ScalarKind::i32}; return true;
    case VK_FORMAT_R32G32_SINT: *info = {8, ScalarKind::i32}; return true;
    case VK_FORMAT_R32G32B32_SINT: *info = {12, ScalarKind::i32}; return true;
    case VK_FORMAT_R32G32B32A32_SINT: *info = {16, ScalarKind::i32}; return true;
    case VK_FORMAT_R32_UINT: *info = {4, ScalarKind::u32}; return true;
    case VK_FORMAT_R32G32_UINT: *info = {8, ScalarKind::u32}; return true;
    case VK_FORMAT_R32G32B32_UINT: *info = {12, ScalarKind::u32}; return true;
    case VK_FORMAT_R32G32B32A32_UINT: *info = {16, ScalarKind::u32}; return true;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SNORM:
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32: *info = {4, ScalarKind::f32}; return true;
    case VK_FORMAT_R8G8B8A8_UINT: *info = {4, ScalarKind::u32}; return true;
    case VK_FORMAT_R8G8B8A8_SINT: *info = {4, ScalarKind::i32}; return true;
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_R16G16_UNORM:
    case VK_FORMAT_R16G16_SNORM: *info = {4, ScalarKind::f32}; return true;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R16G16B16A16_UNORM:
    case VK_FORMAT_R16G16B16A16_SNORM: *info = {8, ScalarKind::f32}; return true;
    case VK_FORMAT_R8_UNORM: *info = {1, ScalarKind::f32}; return true;
    case VK_FORMAT_R8G8_UNORM: *info = {2, ScalarKind::f32}; return true;
    default: return false;
  }
}

std::string glsl_reciprocal_constant(double divisor) {
  float value = float(1.0 / divisor);
  uint32_t bits = 0;
  std::memcpy(&bits, &value, 4);
  char text[48];
  std::snprintf(text, sizeof(text), "uintBitsToFloat(0x%08xu)", bits);
  return text;
}

std::string vertex_fetch_expression(VkFormat format, const std::string& load, const std::string& address) {
  auto word = [&](int i) { return load + "(" + address + (i ? " + " + std::to_string(4 * i) + "u" : "") + ")"; };
  const std::string w0 = word(0);
  // Unsigned bytes / shorts of the first word(s), as uvec4.
  const std::string bytes = "((uvec4(" + w0 + ") >> uvec4(0u, 8u, 16u, 24u)) & 0xffu)";
  const std::string sbytes = "(ivec4(uvec4(" + w0 + ") << uvec4(24u, 16u, 8u, 0u)) >> 24)";
  const std::string halves = "((uvec4(" + w0 + ", " + w0 + ", " + word(1) + ", " + word(1) +
                             ") >> uvec4(0u, 16u, 0u, 16u)) & 0xffffu)";
  const std::string shalves = "(ivec4(uvec4(" + w0 + ", " + w0 + ", " + word(1) + ", " + word(1) +
                              ") << uvec4(16u, 0u, 16u, 0u)) >> 16)";
  const std::string unorm8 = glsl_reciprocal_constant(255.0), snorm8 = glsl_reciprocal_constant(127.0);
  const std::string unorm16 = glsl_reciprocal_constant(65535.0), snorm16 = glsl_reciprocal_constant(32767.0);
  switch (format) {
    case VK_FORMAT_R32_SFLOAT: return "vec4(uintBitsToFloat(" + w0 + "), 0.0, 0.0, 1.0)";
    case VK_FORMAT_R32G32_SFLOAT: return "vec4(uintBitsToFloat(uvec2(" + w0 + ", " + word(1) + ")), 0.0, 1.0)";
    case VK_FORMAT_R32G32B32_SFLOAT:
      return "vec4(uintBitsToFloat(uvec3(" + w0 + ", " + word(1) + ", " + word(2) + ")), 1.0)";
    case VK_FORMAT_R32G32B32A32_SFLOAT:
      return "uintBitsToFloat(uvec4(" + w0 + ", " + word(1) + ", " + word(2) + ", " + word(3) + "))";
    case VK_FORMAT_R32_SINT: return "ivec4(int(" + w0 + "), 0, 0, 1)";
    case VK_FORMAT_R32G32_SINT: return "ivec4(int(" + w0 + "), int(" + word(1) + "), 0, 1)";
    case VK_FORMAT_R32G32B32_SINT: return "ivec4(int(" + w0 + "), int(" + word(1) + "), int(" + word(2) + "), 1)";
    case VK_FORMAT_R32G32B32A32_SINT:
      return "ivec4(uvec4(" + w0 + ", " + word(1) + ", " + word(2) + ", " + word(3) + "))";
    case VK_FORMAT_R32_UINT: return "uvec4(" + w0 + ", 0u, 0u, 1u)";
    case VK_FORMAT_R32G32_UINT: return "uvec4(" + w0 + ", " + word(1) + ", 0u, 1u)";
    case VK_FORMAT_R32G32B32_UINT: return "uvec4(" + w0 + ", " + word(1) + ", " + word(2) + ", 1u)";
    case VK_FORMAT_R32G32B32A32_UINT: return "uvec4(" + w0 + ", " + word(1) + ", " + word(2) + ", " + word(3) + ")";
    case VK_FORMAT_R8G8B8A8_UNORM: return "(vec4(" + bytes + ") * " + unorm8 + ")";
    case VK_FORMAT_B8G8R8A8_UNORM: return "(vec4(" + bytes + ") * " + unorm8 + ").zyxw";
    case VK_FORMAT_R8G8B8A8_SNORM: return "(vec4(" + sbytes + ") * " + snorm8 + ")";
    case VK_FORMAT_R8G8B8A8_UINT: return bytes;
    case VK_FORMAT_R8G8B8A8_SINT: return sbytes;
    case VK_FORMAT_R8_UNORM: return "vec4(float(" + w0 + " & 0xffu) * " + unorm8 + ", 0.0, 0.0, 1.0)";
    case VK_FORMAT_R8G8_UNORM: return "vec4(vec2(" + bytes + ".xy) * " + unorm8 + ", 0.0, 1.0)";
    case VK_FORMAT_R16G16_SFLOAT: return "vec4(unpackHalf2x16(" + w0 + "), 0.0, 1.0)";
    case VK_FORMAT_R16G16_UNORM: return "vec4(vec2(" + halves + ".xy) * " + unorm16 + ", 0.0, 1.0)";
    case VK_FORMAT_R16G16_SNORM: return "vec4(vec2(" + shalves + ".xy) * " + snorm16 + ", 0.0, 1.0)";
    case VK_FORMAT_R16G16B16A16_SFLOAT:
      return "vec4(unpackHalf2x16(" + w0 + "), unpackHalf2x16(" + word(1) + "))";
    case VK_FORMAT_R16G16B16A16_UNORM: return "(vec4(" + halves + ") * " + unorm16 + ")";
    case VK_FORMAT_R16G16B16A16_SNORM: return "(vec4(" + shalves + ") * " + snorm16 + ")";
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
      return "(vec4((uvec4(" + w0 + ") >> uvec4(0u, 10u, 20u, 30u)) & uvec4(0x3ffu, 0x3ffu, 0x3ffu, 3u)) * vec4(" +
             glsl_reciprocal_constant(1023.0) + ", " + glsl_reciprocal_constant(1023.0) + ", " +
             glsl_reciprocal_constant(1023.0) + ", " + glsl_reciprocal_constant(3.0) + "))";
    default: return "";
  }
}

}  // namespace pom::shader
