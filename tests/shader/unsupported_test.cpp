// Inputs the translator cannot handle must produce an "unsupported: <reason>" result
// (never a wrong shader): one test per reason.
#include <gtest/gtest.h>

#include "fs_query_lod.frag.h"
#include "fs_sample_id.frag.h"
#include "gs_passthrough.geom.h"
#include "shader/interface_rewriter.h"
#include "shader/translator.h"
#include "vs_layer.vert.h"
#include "vs_passthrough.vert.h"

namespace pom::shader_test {
namespace {

using pom::shader::ShaderTranslator;
using pom::shader::TranslationResult;

template <size_t N>
TranslationResult fragment(const uint32_t (&code)[N]) {
  ShaderTranslator translator;
  pom::shader::FragmentRequest request;
  request.source.code = code;
  request.source.size_bytes = sizeof(code);
  return translator.translate_fragment(request);
}

template <size_t N>
TranslationResult vertex(const uint32_t (&code)[N], pom::shader::VertexInputState input = {}) {
  ShaderTranslator translator;
  pom::shader::VertexRequest request;
  request.source.code = code;
  request.source.size_bytes = sizeof(code);
  request.input = input;
  return translator.translate_vertex(request);
}

void expect_unsupported(const TranslationResult& r, const std::string& reason) {
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.spirv.empty());
  EXPECT_EQ(r.message.rfind("unsupported: ", 0), 0u) << r.message;
  EXPECT_NE(r.message.find(reason), std::string::npos) << r.message;
}

TEST(Unsupported, GeometryStage) {
  pom::shader::SpirvModule module;
  std::string error;
  ASSERT_TRUE(module.parse(gs_passthrough_geom_spv, sizeof(gs_passthrough_geom_spv) / 4, &error));
  auto outcome = pom::shader::rewrite_interface(module, spv::ExecutionModel::Geometry, "main");
  EXPECT_FALSE(outcome.ok);
  EXPECT_EQ(outcome.message.rfind("unsupported: ", 0), 0u);
}

TEST(Unsupported, GeometryCapabilityInVertexRequest) {
  expect_unsupported(vertex(gs_passthrough_geom_spv), "geometry or tessellation");
}

// textureQueryLod is translated when the request carries the sampler's state
// (FragmentImage.MatchesNative/QueryLod_*); without it the answer cannot be computed.
TEST(Unsupported, TextureQueryLodWithoutSamplerState) {
  expect_unsupported(fragment(fs_query_lod_frag_spv), "OpImageQueryLod needs the sampler's state");
}

TEST(Unsupported, PerSampleShading) { expect_unsupported(fragment(fs_sample_id_frag_spv), "per-sample"); }

TEST(Unsupported, LayerOutputBuiltin) { expect_unsupported(vertex(vs_layer_vert_spv), "builtin Layer"); }

TEST(Unsupported, VertexFormatOutsideTheList) {
  pom::shader::VertexInputState input;
  input.bindings = {{0, 32, VK_VERTEX_INPUT_RATE_VERTEX}};
  input.attributes = {{0, 0, VK_FORMAT_R64G64_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 16}};
  expect_unsupported(vertex(vs_passthrough_vert_spv, input), "vertex attribute format");
}

TEST(Unsupported, MalformedCodeIsAnError) {
  const uint32_t junk[6] = {1, 2, 3, 4, 5, 6};
  ShaderTranslator translator;
  pom::shader::VertexRequest request;
  request.source.code = junk;
  request.source.size_bytes = sizeof(junk);
  TranslationResult r = translator.translate_vertex(request);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message.rfind("error: ", 0), 0u) << r.message;
}

}  // namespace
}  // namespace pom::shader_test
