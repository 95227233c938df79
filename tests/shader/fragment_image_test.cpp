// Fragment translation against native rendering: every corpus fragment shader draws the
// same scene natively (graphics pipeline on lavapipe) and translated (compute on the
// quads and planes of the CPU reference of llvmpipe's setup); the images must be
// identical bit for bit, with both quad-operation paths. No tolerance anywhere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <set>

#include "fragment_compare.h"
#include "fs_bias_nearest_mip.frag.h"
#include "fs_builtins.frag.h"
#include "fs_control_flow.frag.h"
#include "fs_control_flow.frag.opt.h"
#include "fs_cube.frag.h"
#include "fs_cube_bias.frag.h"
#include "fs_demote.frag.h"
#include "fs_depth_sample_mask.frag.h"
#include "fs_derivatives.frag.h"
#include "fs_derivatives.frag.opt.h"
#include "fs_discard_call_loop.frag.h"
#include "fs_discard_loop.frag.h"
#include "fs_discard_loop.frag.opt.h"
#include "fs_discard_loop_helpers.frag.h"
#include "fs_discard_only_exit.frag.h"
#include "fs_dynamic_offset.frag.h"
#include "fs_flat_color.frag.h"
#include "fs_hlsl_discard_loop.hlsl.h"
#include "fs_hlsl_texture.hlsl.h"
#include "fs_math.frag.h"
#include "fs_math_contraction.frag.h"
#include "fs_multiple_outputs.frag.h"
#include "fs_point_coord.frag.h"
#include "fs_push_constants.frag.h"
#include "fs_push_descriptors.frag.h"
#include "fs_query_lod.frag.h"
#include "fs_query_lod_cube.frag.h"
#include "fs_separate_sampler.frag.h"
#include "fs_separate_sampler.frag.opt.h"
#include "fs_side_effects.frag.h"
#include "fs_side_effects.frag.opt.h"
#include "fs_storage_read.frag.h"
#include "fs_texel_buffer.frag.h"
#include "fs_texture_lod.frag.h"
#include "fs_texture_mips.frag.h"
#include "fs_texture_mips.frag.opt.h"
#include "fs_texture_mips.frag.v10.h"
#include "fs_varying.frag.v10.h"
#include "fs_texture_variants.frag.h"
#include "fs_uniform_buffer.frag.h"
#include "fs_uniform_buffer.frag.opt.h"
#include "fs_varying.frag.h"

namespace pom::shader_test {
namespace {

using pom::shader::QuadOperations;

struct FragmentCase {
  const char* name;
  std::vector<uint32_t> spirv;
  float lo, hi;                 // range of the scene's float varyings
  uint32_t integer_components;  // varying components holding integers
};

const std::vector<FragmentCase>& cases() {
  static const std::vector<FragmentCase> all = {
      {"FlatColor", words_of(fs_flat_color_frag_spv), 0.0f, 1.0f, 0},
      {"Varying", words_of(fs_varying_frag_spv), -1.0f, 2.0f, 0},
      {"Builtins", words_of(fs_builtins_frag_spv), 0.0f, 1.0f, 0},
      {"Derivatives", words_of(fs_derivatives_frag_spv), -3.0f, 5.0f, 0xfu << 8},
      {"TextureLod", words_of(fs_texture_lod_frag_spv), 0.0f, 1.5f, 0},
      {"TextureMips", words_of(fs_texture_mips_frag_spv), -12.0f, 12.0f, 0},
      {"DiscardLoop", words_of(fs_discard_loop_frag_spv), 0.0f, 1.3f, 0},
      {"DiscardCallLoop", words_of(fs_discard_call_loop_frag_spv), 0.0f, 0.8f, 0},
      {"DiscardLoopHelpers", words_of(fs_discard_loop_helpers_frag_spv), 0.0f, 0.8f, 0},
      {"DiscardOnlyExit", words_of(fs_discard_only_exit_frag_spv), 0.0f, 1.0f, 0},
      {"Demote", words_of(fs_demote_frag_spv), 0.0f, 1.0f, 0},
      {"SideEffects", words_of(fs_side_effects_frag_spv), 0.0f, 1.0f, 0},
      // Descriptors and push constants (fragment_compare.h lists the bindings).
      {"UniformBuffer", words_of(fs_uniform_buffer_frag_spv), -1.0f, 2.0f, 0},
      {"PushConstants", words_of(fs_push_constants_frag_spv), -2.0f, 2.0f, 0},
      {"StorageRead", words_of(fs_storage_read_frag_spv), 0.0f, 1.0f, 0x3u << 4},
      {"SeparateSampler", words_of(fs_separate_sampler_frag_spv), 0.0f, 1.5f, 0},
      {"TexelBuffer", words_of(fs_texel_buffer_frag_spv), 0.0f, 1.0f, 0x1u},
      {"DynamicOffset", words_of(fs_dynamic_offset_frag_spv), 0.0f, 1.0f, 0},
      // Outputs, control flow, texturing, arithmetic.
      {"MultipleOutputs", words_of(fs_multiple_outputs_frag_spv), -1.0f, 2.0f, 0x3u << 4},
      {"ControlFlow", words_of(fs_control_flow_frag_spv), 0.0f, 1.2f, 0},
      {"TextureVariants", words_of(fs_texture_variants_frag_spv), 0.0f, 1.5f, 0},
      {"Math", words_of(fs_math_frag_spv), -2.0f, 2.0f, 0},
      {"MathContraction", words_of(fs_math_contraction_frag_spv), -2.0f, 2.0f, 0},
      {"BiasNearestMip", words_of(fs_bias_nearest_mip_frag_spv), 0.0f, 1.5f, 0},
      {"QueryLod", words_of(fs_query_lod_frag_spv), 0.0f, 1.5f, 0},
      {"CubeMap", words_of(fs_cube_frag_spv), -1.0f, 1.0f, 0},
      {"CubeMapBias", words_of(fs_cube_bias_frag_spv), -1.0f, 1.0f, 0},
      {"QueryLodCube", words_of(fs_query_lod_cube_frag_spv), -1.0f, 1.0f, 0},
      {"DepthSampleMask", words_of(fs_depth_sample_mask_frag_spv), -1.0f, 2.0f, 0},
      // HLSL through glslang's HLSL front end.
      {"HlslTexture", words_of(fs_hlsl_texture_hlsl_spv), 0.0f, 1.2f, 0},
      {"HlslDiscardLoop", words_of(fs_hlsl_discard_loop_hlsl_spv), 0.0f, 0.5f, 0},
      // spirv-opt -O builds (tests/shader/CMakeLists.txt).
      {"ControlFlowOpt", words_of(fs_control_flow_frag_opt_spv), 0.0f, 1.2f, 0},
      {"DerivativesOpt", words_of(fs_derivatives_frag_opt_spv), -3.0f, 5.0f, 0xfu << 8},
      {"DiscardLoopOpt", words_of(fs_discard_loop_frag_opt_spv), 0.0f, 1.3f, 0},
      {"SeparateSamplerOpt", words_of(fs_separate_sampler_frag_opt_spv), 0.0f, 1.5f, 0},
      {"SideEffectsOpt", words_of(fs_side_effects_frag_opt_spv), 0.0f, 1.0f, 0},
      {"TextureMipsOpt", words_of(fs_texture_mips_frag_opt_spv), -12.0f, 12.0f, 0},
      // SPIR-V 1.0 builds (applications ship them; the wrapper is SPIR-V 1.3).
      {"VaryingSpirv10", words_of(fs_varying_frag_v10_spv), -1.0f, 2.0f, 0},
      {"TextureMipsSpirv10", words_of(fs_texture_mips_frag_v10_spv), -12.0f, 12.0f, 0},
      {"UniformBufferOpt", words_of(fs_uniform_buffer_frag_opt_spv), -1.0f, 2.0f, 0},
  };
  return all;
}

struct Param {
  size_t index;
  QuadOperations quads;
};

class FragmentImage : public ::testing::TestWithParam<Param> {
 protected:
  static ShaderGpu& gpu() {
    static ShaderGpu instance;
    return instance;
  }
};

TEST_P(FragmentImage, MatchesNative) {
  const FragmentCase& c = cases()[GetParam().index];
  if (GetParam().quads == QuadOperations::subgroup && !gpu().quad_ops_in_compute())
    GTEST_SKIP() << "device has no quad operations in compute";
  pom::shader::ShaderTranslator translator;
  pom::shader::FragmentRequest request;
  request.source.code = c.spirv.data();
  request.source.size_bytes = c.spirv.size() * 4;
  request.options.layer_set = 1;
  request.options.quad_operations = GetParam().quads;
  request.options.samplers = fragment_sampler_states();
  pom::shader::TranslationResult r = translator.translate_fragment(request);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(pom::shader::validate_spirv(r.spirv), "");

  Scene scene = make_scene(7, c.lo, c.hi, c.integer_components);
  FragmentResources res = make_fragment_resources(gpu());
  std::vector<uint32_t> native_depth, translated_depth;
  Images native = render_native(gpu(), c.spirv, r, scene, res, &native_depth);
  std::vector<uint32_t> native_storage(res.storage.size / 4);
  std::memcpy(native_storage.data(), res.storage.mapped, size_t(res.storage.size));
  Images translated = render_translated(gpu(), r, scene, res, &translated_depth);
  std::vector<uint32_t> translated_storage(res.storage.size / 4);
  std::memcpy(translated_storage.data(), res.storage.mapped, size_t(res.storage.size));

  ASSERT_FALSE(native.empty());
  EXPECT_GT(written_pixels(native[0]), 500u) << "the scene should cover much of the target";
  EXPECT_EQ(compare_images(native, translated, scene.width), "");
  EXPECT_EQ(native_storage, translated_storage) << "storage-buffer side effects differ";
  EXPECT_EQ(native_depth == translated_depth, true) << "gl_FragDepth differs";
  if (r.fragment_layout.writes_depth) {
    EXPECT_FALSE(native_depth.empty());
    EXPECT_GT(std::count(native_depth.begin(), native_depth.end(), 0x3f800000u), 0) << "some pixels stay cleared";
  }
  if (std::string(c.name).rfind("SideEffects", 0) == 0) {
    EXPECT_GT(native_storage[0], 0u);
  }
  if (std::string(c.name) == "TextureLod" || std::string(c.name).rfind("CubeMap", 0) == 0) {
    // Level l's texels have green 28 * l: count the levels the native image shows.
    std::set<int> levels;
    for (size_t p = 0; p < native[0].size() / 4; ++p) {
      if (native[0][4 * p] == kClearBits) continue;
      float g;
      std::memcpy(&g, &native[0][4 * p + 1], 4);
      levels.insert(int(g * 255.0f / 28.0f + 0.5f));
    }
    EXPECT_GE(levels.size(), 5u) << "the scene should minify across at least 5 LOD levels";
  }
}

// The app's set 0 as a push-descriptor set (VK_KHR_push_descriptor): the translated
// pipeline's layout keeps it as set 0 (push descriptors) with the layer's set after it, and
// the app's pushes are replayed at the compute bind point.
class PushDescriptors : public ::testing::TestWithParam<QuadOperations> {
 protected:
  static ShaderGpu& gpu() {
    static ShaderGpu instance;
    return instance;
  }
};

TEST_P(PushDescriptors, MatchesNative) {
  if (!gpu().push_descriptor_set()) GTEST_SKIP() << "device has no VK_KHR_push_descriptor";
  if (GetParam() == QuadOperations::subgroup && !gpu().quad_ops_in_compute())
    GTEST_SKIP() << "device has no quad operations in compute";
  const std::vector<uint32_t> spirv = words_of(fs_push_descriptors_frag_spv);
  pom::shader::ShaderTranslator translator;
  pom::shader::FragmentRequest request;
  request.source.code = spirv.data();
  request.source.size_bytes = spirv.size() * 4;
  request.options.layer_set = 1;
  request.options.quad_operations = GetParam();
  pom::shader::TranslationResult r = translator.translate_fragment(request);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(pom::shader::validate_spirv(r.spirv), "");
  Scene scene = make_scene(11, 0.0f, 1.2f);
  FragmentResources res = make_push_descriptor_resources(gpu());
  Images native = render_native(gpu(), spirv, r, scene, res);
  Images translated = render_translated(gpu(), r, scene, res);
  ASSERT_FALSE(native.empty());
  EXPECT_GT(written_pixels(native[0]), 500u);
  EXPECT_EQ(compare_images(native, translated, scene.width), "");
}

INSTANTIATE_TEST_SUITE_P(QuadPaths, PushDescriptors,
                         ::testing::Values(QuadOperations::subgroup, QuadOperations::shared_memory),
                         [](const ::testing::TestParamInfo<QuadOperations>& p) {
                           return std::string(p.param == QuadOperations::subgroup ? "Subgroup" : "SharedMemory");
                         });

// Points: gl_PointCoord from the sprite planes the primitive records carry after the
// varyings (fragment_wrapper.h), on llvmpipe's point squares (fragment_reference.h); point
// sizes with a fractional snapped width, an odd and an even one.
class PointCoord : public ::testing::TestWithParam<std::tuple<QuadOperations, float>> {
 protected:
  static ShaderGpu& gpu() {
    static ShaderGpu instance;
    return instance;
  }
};

TEST_P(PointCoord, MatchesNative) {
  const QuadOperations quads = std::get<0>(GetParam());
  if (quads == QuadOperations::subgroup && !gpu().quad_ops_in_compute())
    GTEST_SKIP() << "device has no quad operations in compute";
  const std::vector<uint32_t> spirv = words_of(fs_point_coord_frag_spv);
  pom::shader::ShaderTranslator translator;
  pom::shader::FragmentRequest request;
  request.source.code = spirv.data();
  request.source.size_bytes = spirv.size() * 4;
  request.options.layer_set = 1;
  request.options.quad_operations = quads;
  pom::shader::TranslationResult r = translator.translate_fragment(request);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(pom::shader::validate_spirv(r.spirv), "");
  ASSERT_TRUE(r.fragment_layout.point_coord);
  Scene scene = make_point_scene(5, std::get<1>(GetParam()), -1.0f, 2.0f);
  for (SceneVertex& v : scene.vertices) v.slots[1][0] = uint32_t(int32_t(v.slots[1][0] % 50));  // flat int
  FragmentResources res = make_fragment_resources(gpu());
  Images native = render_native(gpu(), spirv, r, scene, res);
  Images translated = render_translated(gpu(), r, scene, res);
  ASSERT_FALSE(native.empty());
  EXPECT_GT(written_pixels(native[0]), 100u);
  EXPECT_EQ(compare_images(native, translated, scene.width), "");
}

INSTANTIATE_TEST_SUITE_P(Sizes, PointCoord,
                         ::testing::Combine(::testing::Values(QuadOperations::subgroup, QuadOperations::shared_memory),
                                            ::testing::Values(3.3f, 5.0f, 8.0f)),
                         [](const ::testing::TestParamInfo<std::tuple<QuadOperations, float>>& p) {
                           return std::string(std::get<0>(p.param) == QuadOperations::subgroup ? "Subgroup"
                                                                                                : "SharedMemory") +
                                  "_Size" + std::to_string(int(std::get<1>(p.param) * 10.0f));
                         });

// Cases that are known to differ from native, and why. They are not run by default
// (gtest's DISABLED_ prefix; run them with --gtest_also_run_disabled_tests), so that the
// comparison itself stays exact for every other case. Each is an open defect of the
// translator, listed in the shader-translation issue.
// None at present: the last ones (cube maps with and without bias, MathContraction,
// Demote on the subgroup path, DiscardLoopHelpers) were made exact, see
// docs/shader-translation.md. A new one is listed here by name (and quad path) with the
// reason, and kept as an open defect of the translator.
const char* known_difference(const std::string& name, QuadOperations quads) {
  (void)name;
  (void)quads;
  return nullptr;
}

std::vector<Param> params(bool known_differences) {
  std::vector<Param> out;
  for (size_t i = 0; i < cases().size(); ++i)
    for (QuadOperations q : {QuadOperations::subgroup, QuadOperations::shared_memory})
      if ((known_difference(cases()[i].name, q) != nullptr) == known_differences) out.push_back({i, q});
  return out;
}

std::string param_name(const ::testing::TestParamInfo<Param>& param_info) {
  return std::string(cases()[param_info.param.index].name) +
         (param_info.param.quads == QuadOperations::subgroup ? "_Subgroup" : "_SharedMemory");
}

INSTANTIATE_TEST_SUITE_P(Corpus, FragmentImage, ::testing::ValuesIn(params(false)), param_name);
INSTANTIATE_TEST_SUITE_P(DISABLED_KnownDifferences, FragmentImage, ::testing::ValuesIn(params(true)), param_name);

}  // namespace
}  // namespace pom::shader_test
