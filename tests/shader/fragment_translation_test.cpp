// Fragment translation: every corpus fragment shader translates with both quad-operation
// paths and the result passes spirv-val; the output layout reflects the shader's outputs.
// (The corpus rendered against native lavapipe: fragment_image_test.cpp.)
#include <gtest/gtest.h>

#include <spirv/unified1/spirv.hpp11>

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
TranslationResult translate_with(ShaderTranslator& translator, const uint32_t (&code)[N], QuadOperations quads,
                                 pom::shader::AnisotropicSamplers anisotropic_samplers) {
  pom::shader::FragmentRequest request;
  request.source.code = code;
  request.source.size_bytes = sizeof(code);
  request.options.layer_set = 1;
  request.options.quad_operations = quads;
  request.options.anisotropic_samplers = anisotropic_samplers;
  return translator.translate_fragment(request);
}

template <size_t N>
TranslationResult translate(const uint32_t (&code)[N], QuadOperations quads) {
  ShaderTranslator translator;
  return translate_with(translator, code, quads, pom::shader::AnisotropicSamplers::none);
}

// How many explicit-LOD sample instructions (plain or projective) the module has.
size_t explicit_lod_samples(const std::vector<uint32_t>& spirv) {
  size_t count = 0;
  for (size_t i = 5; i < spirv.size();) {
    const uint32_t opcode = spirv[i] & 0xFFFFu, words = spirv[i] >> 16;
    if (opcode == uint32_t(spv::Op::OpImageSampleExplicitLod) ||
        opcode == uint32_t(spv::Op::OpImageSampleProjExplicitLod))
      ++count;
    if (words == 0) break;
    i += words;
  }
  return count;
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

// With a possibly anisotropic sampler each 2D implicit-LOD sample without bias (here
// texture() and textureProj()) runs a second time with the SIMD vector's quads exchanged,
// and with only anisotropic samplers the biased one too (its LOD is lp_build_pmin's);
// without anisotropy no sample is repeated, and with samplers of both kinds the biased
// sample is unsupported (its LOD depends on the sampler). One translator makes all: they
// share the wrapper text but need other helpers linked (the wrapper cache is keyed by the
// linkage too).
TEST_P(FragmentTranslation, AnisotropicSamplersRepeatTheSample) {
  using pom::shader::AnisotropicSamplers;
  ShaderTranslator translator;
  TranslationResult none = translate_with(translator, fs_texture_mips_frag_spv, GetParam(), AnisotropicSamplers::none);
  TranslationResult all = translate_with(translator, fs_texture_mips_frag_spv, GetParam(), AnisotropicSamplers::all);
  TranslationResult some = translate_with(translator, fs_texture_mips_frag_spv, GetParam(), AnisotropicSamplers::some);
  ASSERT_TRUE(none.ok) << none.message;
  ASSERT_TRUE(all.ok) << all.message;
  EXPECT_EQ(pom::shader::validate_spirv(none.spirv), "");
  EXPECT_EQ(pom::shader::validate_spirv(all.spirv), "");
  EXPECT_EQ(explicit_lod_samples(none.spirv), 3u);
  EXPECT_EQ(explicit_lod_samples(all.spirv), 6u);
  EXPECT_FALSE(some.ok);
  EXPECT_NE(some.message.find("unsupported: a biased 2D sample"), std::string::npos) << some.message;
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
