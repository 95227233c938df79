// Fragment translation: every corpus fragment shader translates with both quad-operation
// paths and the result passes spirv-val; the output layout reflects the shader's outputs.
// (Image comparison against native rendering is not written yet: see
// docs/shader-translation.md, "Not done".)
#include <gtest/gtest.h>

#include "fs_demote.frag.h"
#include "fs_derivatives.frag.h"
#include "fs_discard_loop.frag.h"
#include "fs_texture_mips.frag.h"
#include "shader/translator.h"

namespace pom::shader_test {
namespace {

using pom::shader::QuadOperations;
using pom::shader::ShaderTranslator;
using pom::shader::TranslationResult;

template <size_t N>
TranslationResult translate(const uint32_t (&code)[N], QuadOperations quads) {
  ShaderTranslator translator;
  pom::shader::FragmentRequest request;
  request.source.code = code;
  request.source.size_bytes = sizeof(code);
  request.options.layer_set = 1;
  request.options.quad_operations = quads;
  return translator.translate_fragment(request);
}

class FragmentTranslation : public ::testing::TestWithParam<QuadOperations> {};

TEST_P(FragmentTranslation, DerivativesValidate) {
  TranslationResult r = translate(fs_derivatives_frag_spv, GetParam());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(pom::shader::validate_spirv(r.spirv), "");
  EXPECT_EQ(r.fragment_layout.input_slots, 3u);
  EXPECT_EQ(r.fragment_layout.interpolation[1], pom::shader::Interpolation::noperspective);
  EXPECT_EQ(r.fragment_layout.interpolation[2], pom::shader::Interpolation::flat);
}

TEST_P(FragmentTranslation, ImplicitLodSamplingValidates) {
  TranslationResult r = translate(fs_texture_mips_frag_spv, GetParam());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(pom::shader::validate_spirv(r.spirv), "");
}

TEST_P(FragmentTranslation, DiscardInLoopAndFunctionValidates) {
  TranslationResult r = translate(fs_discard_loop_frag_spv, GetParam());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(pom::shader::validate_spirv(r.spirv), "");
  EXPECT_EQ(r.fragment_layout.color_locations, 2u);
  EXPECT_EQ(r.fragment_layout.color_kind[1], pom::shader::ScalarKind::u32);
  EXPECT_TRUE(r.fragment_layout.writes_depth);
}

TEST_P(FragmentTranslation, DemoteValidates) {
  TranslationResult r = translate(fs_demote_frag_spv, GetParam());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(pom::shader::validate_spirv(r.spirv), "");
}

INSTANTIATE_TEST_SUITE_P(QuadPaths, FragmentTranslation,
                         ::testing::Values(QuadOperations::subgroup, QuadOperations::shared_memory),
                         [](const ::testing::TestParamInfo<QuadOperations>& param_info) {
                           return param_info.param == QuadOperations::subgroup ? std::string("Subgroup")
                                                                         : std::string("SharedMemory");
                         });

}  // namespace
}  // namespace pom::shader_test
