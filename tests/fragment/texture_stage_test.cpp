// The fragment machine (runtime/machine/fragment_machine.h) with the real texture stage:
// random triangles (random_triangles.h) with per-vertex colour varyings go through the
// CPU geometry stage and distribution processor, then FragmentMachine::run pumps
// rasterizer.comp (with texture_gather.glsl) -> the app's fragment shader translated by
// pom::shader::ShaderTranslator, which sends the shaded quads -> fragment_processor.comp, and
// display.comp stores the fragment memory into the image buffers. Checked:
//   - colour and depth identical (bit for bit) to native lavapipe drawing the same
//     triangles with the same vertex data and fragment shader (one draw; D32_SFLOAT depth
//     and the colour target cleared to fixed values), for a smooth varying, a flat one,
//     discard, gl_FragCoord / gl_FrontFacing, and the app's own uniform buffer and push
//     constants (bound through TextureShader::bind_app_resources, the machine's set at 1),
//     on R8G8B8A8 and B8G8R8A8 targets (the fragment processor reads B8G8R8A8 memory), one pass or several on one machine;
//   - ring canaries intact; every quad the rasterizers made shaded once, sent once or
//     dropped for having lost every pixel to discard, and merged once; every fragment
//     processor followed every NextR and completed every barrier.
// Parameterised over n = 1, 2, 4, 16, 64, an odd size (67x45, not a multiple of 2 or of
// any workgroup size), minimum FIFOs (one entry per ring) and batches of one quad. Bad
// configurations and passes must fail with an error and a log line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/log.h"
#include "distribution/pomegranate_policy.h"
#include "records/ring_records.h"
#include "texture_stage_scene.h"

namespace {

namespace rec = pom::records;
using namespace pom::texture_test;
using pom::harness::ContextOptions;
using pom::harness::GpuContext;
using pom::machine::FragmentMachine;
using pom::machine::FragmentMachineConfig;

class TextureStage : public ::testing::TestWithParam<TexCase> {};

TEST_P(TextureStage, MatchesNativeLavapipe) {
  const TexCase tc = GetParam();
  render_and_compare(tc, {Pass{tc.shader, tc.state, 0, 3 * tc.triangles}});
}

TexCase tiny(TexCase c, uint32_t prim, uint32_t raster, uint32_t frag, uint32_t batch) {
  c.prim_fifo = prim;
  c.raster_fifo = raster;
  c.frag_fifo = frag;
  c.batch = batch;
  c.name = "tiny";
  return c;
}

TexCase validated(TexCase c) {
  c.validation = true;
  c.name = "validation";
  return c;
}

TexCase bgra(TexCase c) {
  c.bgra = true;
  c.name = "bgra";
  return c;
}

std::string case_name(const ::testing::TestParamInfo<TexCase>& info) {
  const TexCase& c = info.param;
  static const char* const shaders[] = {"smooth", "flat", "discard", "fragcoord", "tinted"};
  static const char* const ops[] = {"never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always"};
  std::string state = c.state.blend ? "_blend" : "";
  if (c.state.depth_test) state += "_" + std::string(ops[c.state.compare & 7]);
  return std::string(shaders[int(c.shader)]) + state + "_n" + std::to_string(c.n) + "_" + std::to_string(c.width) +
         "x" + std::to_string(c.height) + "_s" + std::to_string(c.seed) + (c.name[0] ? "_" + std::string(c.name) : "") +
         "_p" + std::to_string(c.prim_fifo) + "_r" + std::to_string(c.raster_fifo) + "_f" +
         std::to_string(c.frag_fifo) + "_b" + std::to_string(c.batch);
}

const NativeState kLess{};
const NativeState kBlend{true, true, VK_COMPARE_OP_LESS, true};
const NativeState kBlendOnly{false, false, VK_COMPARE_OP_ALWAYS, true};
const NativeState kLessEqual{true, true, VK_COMPARE_OP_LESS_OR_EQUAL, false};

INSTANTIATE_TEST_SUITE_P(
    Scenes, TextureStage,
    ::testing::Values(
        // Smooth colour: n = 1, 2, 4, 16, 64 on the odd size, and a larger target.
        TexCase{1, 67, 45, 90, 11, Shader::smooth, kLess}, TexCase{2, 67, 45, 90, 11, Shader::smooth, kLess},
        TexCase{4, 67, 45, 90, 11, Shader::smooth, kLess}, TexCase{16, 67, 45, 90, 11, Shader::smooth, kLess},
        TexCase{64, 67, 45, 90, 11, Shader::smooth, kLess}, TexCase{16, 129, 97, 120, 23, Shader::smooth, kBlend},
        TexCase{4, 67, 45, 90, 43, Shader::smooth, kBlendOnly},
        // A flat varying from the provoking vertex.
        TexCase{4, 67, 45, 90, 13, Shader::flat, kLess}, TexCase{64, 67, 45, 90, 13, Shader::flat, kLessEqual},
        // Discard: lanes and whole quads removed after shading.
        TexCase{2, 67, 45, 90, 17, Shader::discard, kLess}, TexCase{16, 67, 45, 90, 17, Shader::discard, kBlend},
        // gl_FragCoord and gl_FrontFacing.
        TexCase{4, 67, 45, 90, 19, Shader::frag_coord, kLessEqual},
        TexCase{64, 129, 97, 120, 19, Shader::frag_coord, kLess},
        // The app's uniform buffer and push constants, the machine's set after the app's.
        TexCase{4, 67, 45, 90, 67, Shader::tinted, kBlend}, TexCase{64, 129, 97, 120, 67, Shader::tinted, kLess},
        // B8G8R8A8 target: the fragment processors convert the attachment's byte order.
        bgra(TexCase{4, 67, 45, 90, 29, Shader::smooth, kBlend}),
        // Minimum FIFOs (one entry per ring) and batches of one record.
        tiny(TexCase{1, 67, 45, 40, 31, Shader::smooth, kBlendOnly}, 1, 1, 1, 1),
        tiny(TexCase{4, 67, 45, 80, 37, Shader::discard, kBlend}, 1, 1, 1, 32),
        tiny(TexCase{16, 67, 45, 40, 41, Shader::flat, kLess}, 1, 1, 1, 1),
        tiny(TexCase{64, 67, 45, 30, 47, Shader::frag_coord, kBlend}, 1, 1, 1, 32),
        // The machine's own Vulkan usage (buffers, barriers, indirect dispatch) under validation.
        validated(TexCase{4, 67, 45, 60, 53, Shader::discard, kLess}),
        validated(tiny(TexCase{16, 67, 45, 30, 59, Shader::smooth, kBlend}, 1, 1, 1, 2))),
    case_name);

// Several passes on one machine, as the layer runs a render pass whose draws change the
// fragment shader or state: the framebuffer memory carries over from pass to pass.
TEST(TextureStageMultiPass, PassesWithOtherShadersAndStateShareTheFramebuffer) {
  const TexCase tc{4, 67, 45, 120, 61, Shader::smooth, kLess};
  render_and_compare(tc, {Pass{Shader::smooth, kLess, 0, 90}, Pass{Shader::frag_coord, kBlend, 90, 90},
                          Pass{Shader::tinted, kLess, 180, 90}, Pass{Shader::discard, kLessEqual, 270, 90}});
}

// Several fragment states in one run (the layer's many draws of one shader): state
// commands in the streams switch the fragment processors between them, which must merge
// each quad with its own draw's state, exactly as separate runs and native lavapipe do.
// An equal state met again reuses its index.
class TextureStageStates : public ::testing::TestWithParam<TexCase> {};

TEST_P(TextureStageStates, SeveralStatesInOneRunMatchNativeLavapipe) {
  const TexCase tc = GetParam();
  render_and_compare(tc,
                     {Pass{Shader::smooth, kLess, 0, 60}, Pass{Shader::smooth, kBlend, 60, 60},
                      Pass{Shader::smooth, kLess, 120, 30}, Pass{Shader::smooth, kBlendOnly, 150, 60},
                      Pass{Shader::smooth, kLessEqual, 210, 60}, Pass{Shader::frag_coord, kBlend, 270, 30},
                      Pass{Shader::frag_coord, kLess, 300, 60}},
                     true);
}

INSTANTIATE_TEST_SUITE_P(Scenes, TextureStageStates,
                         ::testing::Values(TexCase{1, 67, 45, 120, 73, Shader::smooth, kLess},
                                           TexCase{2, 67, 45, 120, 73, Shader::smooth, kLess},
                                           TexCase{4, 67, 45, 120, 73, Shader::smooth, kLess},
                                           TexCase{16, 67, 45, 120, 73, Shader::smooth, kLess},
                                           TexCase{64, 67, 45, 120, 73, Shader::smooth, kLess},
                                           tiny(TexCase{4, 67, 45, 120, 79, Shader::smooth, kLess}, 1, 1, 1, 1)),
                         case_name);

std::vector<std::string> g_log_lines;
void capture_log(const std::string& line) { g_log_lines.push_back(line); }

bool logged(const char* text) {
  for (const std::string& line : g_log_lines)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

// Bad configurations and passes get an error result and a log line, never a dispatch.
TEST(FragmentMachineInput, RejectsBadConfigurationsAndPassesWithALogLine) {
  GpuContext ctx{ContextOptions{}};
  const pom::gpu::DeviceContext dc = device_context(ctx);
  g_log_lines.clear();
  pom::set_log_sink(capture_log);
  FragmentMachineConfig bad;
  bad.pipelines = 65;
  bad.width = bad.height = 8;
  FragmentMachine machine;
  EXPECT_EQ(machine.create(dc, bad), VK_ERROR_INITIALIZATION_FAILED);
  EXPECT_TRUE(logged("pipelines 65"));
  bad.pipelines = 2;
  bad.max_buffer_bytes = 1024;
  EXPECT_EQ(machine.create(dc, bad), VK_ERROR_OUT_OF_DEVICE_MEMORY);
  EXPECT_TRUE(logged("more than the 1024"));

  TexCase tc{2, 16, 16, 10, 71, Shader::smooth, kLess};
  FragmentMachineConfig config = machine_config(tc);
  config.max_primitive_words = rec::kPrimFixedWords;  // no room for the colour varying
  ASSERT_EQ(machine.create(dc, config), VK_SUCCESS);
  const pom::machine::TextureShader shader = make_shader(ctx, dc, machine, Shader::smooth);
  const std::vector<float> vertices = scene_vertices(tc);
  pom::geometry::GeometryConfig geometry;
  const auto distributor = [&geometry](uint32_t n) {
    return pom::distribution::Distributor(n, std::make_unique<pom::distribution::PomegranatePolicy>(geometry));
  };
  pom::distribution::Distributor d = distributor(2);
  run_geometry(vertices, shader.output, tc.width, tc.height, d);
  EXPECT_EQ(machine.run(d, shader, pom::machine::FragmentState{}, nullptr), VK_ERROR_UNKNOWN);
  EXPECT_TRUE(logged("exceeds the primitive ring's"));

  pom::distribution::Distributor four = distributor(4);
  run_geometry(vertices, shader.output, tc.width, tc.height, four);
  EXPECT_EQ(machine.run(four, shader, pom::machine::FragmentState{}, nullptr), VK_ERROR_UNKNOWN);
  EXPECT_TRUE(logged("4 rasterizers, the machine 2"));

  pom::distribution::Distributor open = distributor(2);
  open.begin_pass();  // no end_pass(): the fragment processors would never know the pass ended
  const uint32_t draw[3] = {0, 0, 1};
  open.broadcast_state(rec::kStateDraw, draw, 3);
  EXPECT_EQ(machine.run(open, shader, pom::machine::FragmentState{}, nullptr), VK_ERROR_UNKNOWN);
  EXPECT_TRUE(logged("end-of-pass"));

  // A shader without colour outputs is fine (the attachments keep their contents); an
  // output of the wrong kind for its attachment is not.
  pom::machine::TextureShader integer_colour = shader;
  integer_colour.output.color_kind[0] = pom::shader::ScalarKind::u32;
  EXPECT_EQ(machine.run(d, integer_colour, pom::machine::FragmentState{}, nullptr), VK_ERROR_UNKNOWN);
  EXPECT_TRUE(logged("does not match its attachment's format"));

  // A run takes 1..kFsMaxRunStates states, and a state command names one of them.
  EXPECT_EQ(machine.run(d, shader, std::vector<pom::machine::FragmentState>{}, nullptr), VK_ERROR_UNKNOWN);
  EXPECT_TRUE(logged("0 fragment states in a run"));
  EXPECT_EQ(machine.run(d, shader, std::vector<pom::machine::FragmentState>(rec::kFsMaxRunStates + 1), nullptr),
            VK_ERROR_UNKNOWN);
  EXPECT_TRUE(logged("fragment states in a run (1..64)"));
  pom::set_log_sink(nullptr);
}

// A state command naming a state the run does not have is a protocol error the fragment
// processors report (the run fails with a log line, it does not hang).
TEST(FragmentMachineInput, StateCommandNamingNoStateOfTheRunFails) {
  GpuContext ctx{ContextOptions{}};
  const pom::gpu::DeviceContext dc = device_context(ctx);
  g_log_lines.clear();
  pom::set_log_sink(capture_log);
  const TexCase tc{2, 16, 16, 10, 71, Shader::smooth, kLess};
  FragmentMachine machine;
  ASSERT_EQ(machine.create(dc, machine_config(tc)), VK_SUCCESS);
  const pom::machine::TextureShader shader = make_shader(ctx, dc, machine, Shader::smooth);
  const std::vector<float> vertices = scene_vertices(tc);
  pom::geometry::GeometryConfig geometry;
  pom::distribution::Distributor d(2, std::make_unique<pom::distribution::PomegranatePolicy>(geometry));
  d.begin_pass();
  const uint32_t missing = 2;
  EXPECT_TRUE(d.broadcast_state(rec::kStateFragmentState, &missing, 1));
  append_geometry(vertices, shader.output, tc.width, tc.height, d);
  d.end_pass();
  const std::vector<pom::machine::FragmentState> two(2);
  EXPECT_EQ(machine.run(d, shader, two, nullptr), VK_ERROR_UNKNOWN);
  EXPECT_TRUE(logged("ordering errors"));
  pom::set_log_sink(nullptr);
}

}  // namespace
