// Vertex translation: each corpus vertex shader is translated to compute, validated with
// spirv-val, run on the same vertex data and draw parameters as a native lavapipe draw,
// and its post-transform vertices are compared bit for bit with the transform-feedback
// capture of the native draw.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>

#include "shader/translator.h"
#include "shader_gpu.h"
#include "xfb_capture.h"
#include "vs_draw_parameters.vert.h"
#include "vs_formats.vert.h"
#include "vs_passthrough.vert.h"

namespace pom::shader_test {
namespace {

using pom::shader::ShaderTranslator;
using pom::shader::TranslationResult;
using pom::shader::VertexInputState;

ShaderGpu& gpu() {
  static std::unique_ptr<ShaderGpu> instance = std::make_unique<ShaderGpu>();
  return *instance;
}

struct VertexCase {
  std::vector<uint32_t> spirv;
  VertexInputState input;
  std::vector<std::vector<uint8_t>> buffers;
  VertexDraw draw;
};

// Translates, validates, runs both ways and compares every captured word.
void expect_bit_exact(const VertexCase& c) {
  ShaderTranslator translator;
  pom::shader::VertexRequest request;
  request.source.code = c.spirv.data();
  request.source.size_bytes = c.spirv.size() * 4;
  request.input = c.input;
  request.layer_set = 0;
  TranslationResult result = translator.translate_vertex(request);
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_EQ(pom::shader::validate_spirv(result.spirv), "");
  ShaderGpu& g = gpu();
  VkPipelineLayout native_layout = g.pipeline_layout({});
  std::vector<uint32_t> native =
      capture_native(g, c.spirv, result.vertex_layout, c.input, c.buffers, c.draw, native_layout, VK_NULL_HANDLE, {});
  std::vector<uint32_t> translated =
      run_translated(g, result.spirv, result.vertex_layout, c.input, c.buffers, c.draw, {}, VK_NULL_HANDLE, {}, {});
  std::vector<bool> mask = captured_words(c.spirv, result.vertex_layout);
  const uint32_t stride = result.vertex_layout.stride();
  ASSERT_EQ(native.size(), translated.size());
  size_t differences = 0, compared = 0, nonzero = 0;
  for (size_t i = 0; i < native.size(); ++i) {
    if (!mask[i % stride]) continue;
    ++compared;
    nonzero += native[i] != 0;
    if (native[i] != translated[i] && differences++ < 10)
      ADD_FAILURE() << "vertex " << i / stride << " word " << i % stride << ": native 0x" << std::hex << native[i]
                    << " translated 0x" << translated[i];
  }
  EXPECT_EQ(differences, 0u);
  // The comparison must not be vacuous: the capture holds real data.
  EXPECT_GT(compared, 0u);
  EXPECT_GT(nonzero, compared / 2);
}

std::vector<uint8_t> float_bytes(const std::vector<float>& values) {
  std::vector<uint8_t> bytes(values.size() * 4);
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

TEST(VertexTranslation, PassthroughMatchesTransformFeedback) {
  VertexCase c;
  c.spirv = words_of(vs_passthrough_vert_spv);
  c.input.bindings = {{0, 32, VK_VERTEX_INPUT_RATE_VERTEX}};
  c.input.attributes = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 16}};
  std::vector<float> data;
  for (int i = 0; i < 6 * 8; ++i) data.push_back(float(i) * 0.37f - 3.0f);
  c.buffers = {float_bytes(data)};
  c.draw.vertex_count = 6;
  expect_bit_exact(c);
}

// Random vertex data: full-range bytes, except that float formats get finite values.
std::vector<uint8_t> random_bytes(size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> bytes(count);
  for (auto& b : bytes) b = uint8_t(rng());
  return bytes;
}

struct FormatSlot {
  VkFormat format;
  uint32_t size;
  bool is_float32;
  bool is_half;
};

void run_format_case(const std::vector<FormatSlot>& slots, uint32_t seed, uint32_t first_vertex) {
  VertexCase c;
  c.spirv = words_of(vs_formats_vert_spv);
  uint32_t offset = 0;
  for (uint32_t loc = 0; loc < slots.size(); ++loc) {
    c.input.attributes.push_back({loc, 0, slots[loc].format, offset});
    offset += (slots[loc].size + 3) & ~3u;
  }
  const uint32_t stride = offset, vertices = 37;
  c.input.bindings = {{0, stride, VK_VERTEX_INPUT_RATE_VERTEX}};
  std::vector<uint8_t> bytes = random_bytes(size_t(stride) * (vertices + first_vertex), seed);
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<float> value(-1000.0f, 1000.0f);
  for (uint32_t v = 0; v < vertices + first_vertex; ++v)
    for (uint32_t loc = 0; loc < slots.size(); ++loc) {
      uint8_t* p = bytes.data() + v * stride + c.input.attributes[loc].offset;
      if (slots[loc].is_float32)
        for (uint32_t k = 0; k < slots[loc].size / 4; ++k) {
          float f = value(rng);
          std::memcpy(p + 4 * k, &f, 4);
        }
      if (slots[loc].is_half)
        for (uint32_t k = 0; k < slots[loc].size / 2; ++k) p[2 * k + 1] &= 0xbb;  // exponent < 31: no Inf/NaN
    }
  c.buffers = {bytes};
  c.draw.vertex_count = vertices;
  c.draw.first_vertex = first_vertex;
  expect_bit_exact(c);
}

TEST(VertexTranslation, FormatsThirtyTwoBitAndEightBit) {
  run_format_case({{VK_FORMAT_R32_SFLOAT, 4, true, false},
                   {VK_FORMAT_R32G32_SFLOAT, 8, true, false},
                   {VK_FORMAT_R32G32B32_SFLOAT, 12, true, false},
                   {VK_FORMAT_R32G32B32A32_SFLOAT, 16, true, false},
                   {VK_FORMAT_R8G8B8A8_UNORM, 4, false, false},
                   {VK_FORMAT_B8G8R8A8_UNORM, 4, false, false},
                   {VK_FORMAT_R8G8B8A8_SNORM, 4, false, false},
                   {VK_FORMAT_A2B10G10R10_UNORM_PACK32, 4, false, false},
                   {VK_FORMAT_R32_SINT, 4, false, false},
                   {VK_FORMAT_R8G8B8A8_SINT, 4, false, false},
                   {VK_FORMAT_R32_UINT, 4, false, false},
                   {VK_FORMAT_R8G8B8A8_UINT, 4, false, false}},
                  11, 0);
}

TEST(VertexTranslation, FormatsSixteenBitAndSmallUnorm) {
  run_format_case({{VK_FORMAT_R16G16_SFLOAT, 4, false, true},
                   {VK_FORMAT_R16G16B16A16_SFLOAT, 8, false, true},
                   {VK_FORMAT_R16G16_UNORM, 4, false, false},
                   {VK_FORMAT_R16G16B16A16_UNORM, 8, false, false},
                   {VK_FORMAT_R16G16_SNORM, 4, false, false},
                   {VK_FORMAT_R16G16B16A16_SNORM, 8, false, false},
                   {VK_FORMAT_R8_UNORM, 1, false, false},
                   {VK_FORMAT_R8G8_UNORM, 2, false, false},
                   {VK_FORMAT_R32G32_SINT, 8, false, false},
                   {VK_FORMAT_R32G32B32A32_SINT, 16, false, false},
                   {VK_FORMAT_R32G32B32_UINT, 12, false, false},
                   {VK_FORMAT_R32G32B32A32_UINT, 16, false, false}},
                  23, 5);
}

TEST(VertexTranslation, FormatsRemainingIntegerWidths) {
  run_format_case({{VK_FORMAT_R32_SFLOAT, 4, true, false},
                   {VK_FORMAT_R32_SFLOAT, 4, true, false},
                   {VK_FORMAT_R8G8B8A8_UNORM, 4, false, false},
                   {VK_FORMAT_R8G8B8A8_UNORM, 4, false, false},
                   {VK_FORMAT_R8G8B8A8_UNORM, 4, false, false},
                   {VK_FORMAT_R8G8B8A8_UNORM, 4, false, false},
                   {VK_FORMAT_R8G8B8A8_UNORM, 4, false, false},
                   {VK_FORMAT_R8G8B8A8_UNORM, 4, false, false},
                   {VK_FORMAT_R32G32B32_SINT, 12, false, false},
                   {VK_FORMAT_R32G32B32A32_SINT, 16, false, false},
                   {VK_FORMAT_R32G32_UINT, 8, false, false},
                   {VK_FORMAT_R32G32B32A32_UINT, 16, false, false}},
                  37, 2);
}

VertexCase draw_parameters_case() {
  VertexCase c;
  c.spirv = words_of(vs_draw_parameters_vert_spv);
  c.input.bindings = {{0, 8, VK_VERTEX_INPUT_RATE_VERTEX}};
  c.input.attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, 0}};
  std::vector<float> data;
  for (int i = 0; i < 64; ++i) data.push_back(float(i) * 0.125f);
  c.buffers = {float_bytes(data)};
  return c;
}

TEST(VertexTranslation, NonIndexedInstancedWithFirstVertexAndInstance) {
  VertexCase c = draw_parameters_case();
  c.draw.vertex_count = 7;
  c.draw.instance_count = 3;
  c.draw.first_vertex = 4;
  c.draw.first_instance = 2;
  expect_bit_exact(c);
}

TEST(VertexTranslation, IndexedUint32WithVertexOffset) {
  VertexCase c = draw_parameters_case();
  c.draw.indices = {0, 5, 3, 3, 9, 1, 2, 8, 7};
  c.draw.vertex_count = 9;
  c.draw.instance_count = 2;
  c.draw.vertex_offset = 6;
  c.draw.first_instance = 1;
  expect_bit_exact(c);
}

TEST(VertexTranslation, IndexedUint16WithNegativeVertexOffset) {
  VertexCase c = draw_parameters_case();
  c.draw.indices = {10, 12, 11, 20, 14, 13, 30};
  c.draw.index_type = VK_INDEX_TYPE_UINT16;
  c.draw.vertex_count = 7;
  c.draw.vertex_offset = -9;
  expect_bit_exact(c);
}

TEST(VertexTranslation, PerInstanceAttributes) {
  VertexCase c;
  c.spirv = words_of(vs_passthrough_vert_spv);
  c.input.bindings = {{0, 16, VK_VERTEX_INPUT_RATE_VERTEX}, {1, 4, VK_VERTEX_INPUT_RATE_INSTANCE}};
  c.input.attributes = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0}, {1, 1, VK_FORMAT_R8G8B8A8_UNORM, 0}};
  std::vector<float> positions;
  for (int i = 0; i < 4 * 5; ++i) positions.push_back(float(i) - 7.5f);
  c.buffers = {float_bytes(positions), random_bytes(4 * 8, 5)};
  c.draw.vertex_count = 5;
  c.draw.instance_count = 4;
  c.draw.first_instance = 3;
  expect_bit_exact(c);
}

TEST(VertexTranslation, CacheReturnsTheSameTranslation) {
  std::vector<uint32_t> spirv = words_of(vs_passthrough_vert_spv);
  ShaderTranslator translator;
  pom::shader::VertexRequest request;
  request.source.code = spirv.data();
  request.source.size_bytes = spirv.size() * 4;
  request.input.bindings = {{0, 32, VK_VERTEX_INPUT_RATE_VERTEX}};
  request.input.attributes = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 16}};
  TranslationResult first = translator.translate_vertex(request);
  TranslationResult second = translator.translate_vertex(request);
  ASSERT_TRUE(first.ok) << first.message;
  EXPECT_FALSE(first.from_cache);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(first.spirv, second.spirv);
  request.input.attributes[1].format = VK_FORMAT_R8G8B8A8_UNORM;
  TranslationResult third = translator.translate_vertex(request);
  EXPECT_FALSE(third.from_cache);
  EXPECT_EQ(translator.cache_size(), 2u);
}

}  // namespace
}  // namespace pom::shader_test
