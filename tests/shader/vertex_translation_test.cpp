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
#include "vs_aggregates.vert.h"
#include "vs_aggregates.vert.opt.h"
#include "vs_draw_parameters.vert.h"
#include "vs_formats.vert.h"
#include "vs_hlsl.hlsl.h"
#include "vs_hlsl_cbuffer.hlsl.h"
#include "vs_passthrough.vert.h"
#include "vs_storage_instances.vert.h"
#include "vs_storage_instances.vert.opt.h"
#include "vs_texture_fetch.vert.h"
#include "vs_transform.vert.h"
#include "vs_transform.vert.opt.h"
#include "vs_transform.vert.v10.h"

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
  AppResources app;  // the app's set 0 and push constants (none by default)
};

// Translates, validates, runs both ways and compares every captured word.
void expect_bit_exact(const VertexCase& c) {
  ShaderTranslator translator;
  pom::shader::VertexRequest request;
  request.source.code = c.spirv.data();
  request.source.size_bytes = c.spirv.size() * 4;
  request.input = c.input;
  request.layer_set = uint32_t(c.app.set_layouts.size());  // the layer's set follows the app's
  TranslationResult result = translator.translate_vertex(request);
  ASSERT_TRUE(result.ok) << result.message;
  ASSERT_EQ(pom::shader::validate_spirv(result.spirv), "");
  ShaderGpu& g = gpu();
  std::vector<uint32_t> native = capture_native(g, c.spirv, result.vertex_layout, c.input, c.buffers, c.draw, c.app);
  std::vector<uint32_t> translated =
      run_translated(g, result.spirv, result.vertex_layout, c.input, c.buffers, c.draw, c.app);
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

// The app's set 0 for the descriptor-reading corpus shaders, with VERTEX | COMPUTE stage
// bits on every binding and on the push-constant range (what the layer patches into the
// app's layouts), shared by the native and the translated pipeline:
//   binding 0  uniform buffer: 32 floats, word i = ((i * 29) % 23) / 8 - 1.25
//   binding 1  read-only storage buffer: 128 floats, word i = ((i * 53) % 31) / 16 - 0.875
//   binding 2  combined image sampler: 64x64 RGBA8, 7 levels of hash texels, trilinear
//   binding 3  uniform texel buffer: R8G8B8A8_UNORM, 64 texels of hash bytes
//   binding 4  dynamic uniform buffer bound at dynamic offset 256: word i of the buffer
//              = float(i % 19) * 0.0625 - 0.5
//   push constants: 32 bytes, floats 0.5, -0.25, 0.125, 0, 1.5, then zeros
AppResources vertex_app_resources() {
  static AppResources app = [] {
    ShaderGpu& g = gpu();
    AppResources r;
    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
    r.set_layouts = {g.set_layout({{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr},
                                   {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr},
                                   {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages, nullptr},
                                   {3, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1, stages, nullptr},
                                   {4, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, stages, nullptr}})};
    r.set = g.descriptor_set(r.set_layouts[0]);
    std::vector<float> uniforms(32), storage(128), dynamic(64 + 64);
    for (uint32_t i = 0; i < uniforms.size(); ++i) uniforms[i] = float((i * 29) % 23) / 8.0f - 1.25f;
    for (uint32_t i = 0; i < storage.size(); ++i) storage[i] = float((i * 53) % 31) / 16.0f - 0.875f;
    for (uint32_t i = 0; i < dynamic.size(); ++i) dynamic[i] = float(i % 19) * 0.0625f - 0.5f;
    g.write_buffer(r.set, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                   g.buffer(uniforms.size() * 4, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, uniforms.data()));
    g.write_buffer(r.set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                   g.buffer(storage.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, storage.data()));
    std::vector<std::vector<uint8_t>> levels;
    for (uint32_t level = 0, size = 64; size >= 1; ++level, size /= 2) {
      std::vector<uint8_t> texels(size_t(size) * size * 4);
      for (uint32_t t = 0; t < texels.size(); ++t) texels[t] = uint8_t((t * 2654435761u + level * 40503u) >> 13);
      levels.push_back(std::move(texels));
    }
    GpuImage texture = g.texture(VK_FORMAT_R8G8B8A8_UNORM, 64, 64, levels);
    g.write_image(r.set, 2, texture.view,
                  g.sampler(VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT));
    std::vector<uint8_t> texels = random_bytes(64 * 4, 77);
    GpuBuffer texel_buffer = g.buffer(texels.size(), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, texels.data());
    g.write_texel_buffer(r.set, 3, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                         g.buffer_view(texel_buffer, VK_FORMAT_R8G8B8A8_UNORM));
    g.write_buffer_range(r.set, 4, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC,
                         g.buffer(dynamic.size() * 4, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, dynamic.data()), 0, 256);
    r.dynamic_offsets = {256};
    r.push_ranges = {{stages, 0, 32}};
    r.push_constants = float_bytes({0.5f, -0.25f, 0.125f, 0.0f, 1.5f, 0.0f, 0.0f, 0.0f});
    return r;
  }();
  return app;
}

// vs_transform.vert's and vs_hlsl_cbuffer.hlsl's inputs: position, normal (vec3), uv.
VertexCase transform_case(std::vector<uint32_t> spirv) {
  VertexCase c;
  c.spirv = std::move(spirv);
  c.app = vertex_app_resources();
  c.input.bindings = {{0, 32, VK_VERTEX_INPUT_RATE_VERTEX}};
  c.input.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12},
                        {2, 0, VK_FORMAT_R16G16_UNORM, 24}};
  std::vector<uint8_t> bytes = random_bytes(32 * 19, 91);
  std::mt19937 rng(92);
  std::uniform_real_distribution<float> value(-4.0f, 4.0f);
  for (uint32_t v = 0; v < 19; ++v)
    for (uint32_t k = 0; k < 6; ++k) {
      float f = value(rng);
      std::memcpy(&bytes[v * 32 + 4 * k], &f, 4);
    }
  c.buffers = {bytes};
  c.draw.vertex_count = 19;
  c.draw.instance_count = 2;
  return c;
}

TEST(VertexTranslation, UniformBufferAndPushConstants) { expect_bit_exact(transform_case(words_of(vs_transform_vert_spv))); }

TEST(VertexTranslation, UniformBufferAndPushConstantsOptimized) {
  expect_bit_exact(transform_case(words_of(vs_transform_vert_opt_spv)));
}

// A SPIR-V 1.0 module (most applications' shaders) linked with the 1.3 wrapper.
TEST(VertexTranslation, UniformBufferAndPushConstantsSpirv10) {
  const std::vector<uint32_t> words = words_of(vs_transform_vert_v10_spv);
  ASSERT_EQ(words[1], 0x00010000u);
  expect_bit_exact(transform_case(words));
}

TEST(VertexTranslation, HlslCbufferAndPushConstants) {
  expect_bit_exact(transform_case(words_of(vs_hlsl_cbuffer_hlsl_spv)));
}

VertexCase storage_instances_case(std::vector<uint32_t> spirv) {
  VertexCase c;
  c.spirv = std::move(spirv);
  c.app = vertex_app_resources();
  c.input.bindings = {{0, 16, VK_VERTEX_INPUT_RATE_VERTEX}, {1, 8, VK_VERTEX_INPUT_RATE_INSTANCE}};
  c.input.attributes = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0}, {1, 1, VK_FORMAT_R32G32_UINT, 0}};
  std::vector<float> positions;
  for (int i = 0; i < 4 * 9; ++i) positions.push_back(float(i % 11) * 0.375f - 1.5f);
  std::vector<uint8_t> ids = random_bytes(8 * 6, 13);
  c.buffers = {float_bytes(positions), ids};
  c.draw.indices = {0, 3, 1, 8, 2, 2, 7, 4};
  c.draw.vertex_count = 8;
  c.draw.instance_count = 3;
  c.draw.vertex_offset = 1;
  c.draw.first_instance = 2;
  return c;
}

TEST(VertexTranslation, StorageBufferTexelBufferDynamicOffset) {
  expect_bit_exact(storage_instances_case(words_of(vs_storage_instances_vert_spv)));
}

TEST(VertexTranslation, StorageBufferTexelBufferDynamicOffsetOptimized) {
  expect_bit_exact(storage_instances_case(words_of(vs_storage_instances_vert_opt_spv)));
}

TEST(VertexTranslation, TextureFetch) {
  VertexCase c;
  c.spirv = words_of(vs_texture_fetch_vert_spv);
  c.app = vertex_app_resources();
  c.input.bindings = {{0, 8, VK_VERTEX_INPUT_RATE_VERTEX}};
  c.input.attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, 0}};
  std::vector<float> uv;
  for (int i = 0; i < 2 * 23; ++i) uv.push_back(float((i * 7) % 23) / 9.0f - 0.6f);
  c.buffers = {float_bytes(uv)};
  c.draw.vertex_count = 23;
  expect_bit_exact(c);
}

// vs_aggregates.vert: a mat2 attribute (locations 1, 2), matrix, array and struct
// varyings; specialization constants at their defaults.
VertexCase aggregates_case(std::vector<uint32_t> spirv) {
  VertexCase c;
  c.spirv = std::move(spirv);
  c.input.bindings = {{0, 32, VK_VERTEX_INPUT_RATE_VERTEX}};
  c.input.attributes = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
                        {1, 0, VK_FORMAT_R32G32_SFLOAT, 16},
                        {2, 0, VK_FORMAT_R16G16_SNORM, 24}};
  std::vector<float> data;
  for (int i = 0; i < 8 * 11; ++i) data.push_back(float((i * 13) % 17) * 0.25f - 2.0f);
  c.buffers = {float_bytes(data)};
  c.draw.vertex_count = 11;
  return c;
}

TEST(VertexTranslation, AggregateVaryings) { expect_bit_exact(aggregates_case(words_of(vs_aggregates_vert_spv))); }

TEST(VertexTranslation, AggregateVaryingsOptimized) {
  expect_bit_exact(aggregates_case(words_of(vs_aggregates_vert_opt_spv)));
}

TEST(VertexTranslation, HlslVertexId) {
  VertexCase c;
  c.spirv = words_of(vs_hlsl_hlsl_spv);
  c.input.bindings = {{0, 16, VK_VERTEX_INPUT_RATE_VERTEX}};
  c.input.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_B8G8R8A8_UNORM, 12}};
  std::vector<uint8_t> bytes = random_bytes(16 * 12, 3);
  for (uint32_t v = 0; v < 12; ++v)
    for (uint32_t k = 0; k < 3; ++k) {
      float f = float(int(v * 3 + k) - 17) * 0.1875f;
      std::memcpy(&bytes[v * 16 + 4 * k], &f, 4);
    }
  c.buffers = {bytes};
  c.draw.vertex_count = 12;
  c.draw.first_vertex = 3;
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
