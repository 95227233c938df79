// What the texture-stage tests (texture_stage_test.cpp) share: the fragment shaders under
// test, the per-vertex data of a random scene (random_triangles.h), one case's machine
// configuration and state, and render_and_compare(), which draws passes of the scene
// through the CPU geometry stage and FragmentMachine and natively on lavapipe, checks the
// machine's counters and compares colour and depth bit for bit (gtest expectations).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "gpu_context.h"
#include "machine/fragment_machine.h"
#include "vulkan/device_context.h"

namespace pom::texture_test {

enum class Shader {
  smooth,      // the smooth colour varying
  flat,        // a flat varying next to a smooth one
  discard,     // discards where the green varying is high
  frag_coord,  // gl_FragCoord and gl_FrontFacing
  tinted,      // the app's own resources: a uniform buffer (set 0) and push constants
  mrt,         // eight colour outputs (mrt_color.frag)
  uint_color,  // an integer output at location 0 (uint_color.frag)
};

struct NativeState {
  bool depth_test = true, depth_write = true;
  VkCompareOp compare = VK_COMPARE_OP_LESS;
  bool blend = false;
};

struct TexCase {
  uint32_t n;
  uint32_t width, height;
  uint32_t triangles;
  uint32_t seed;
  Shader shader;
  NativeState state;
  uint32_t prim_fifo = 64, raster_fifo = 256, frag_fifo = 64, batch = 32;
  bool bgra = false;
  bool validation = false;  // VK_LAYER_KHRONOS_validation on the context: no errors allowed
  const char* name = "";
};

// One draw of the scene's vertices [first_vertex, first_vertex + vertex_count): natively
// a pipeline and a vkCmdDraw, for the machine one distributor pass and one run().
struct Pass {
  Shader shader;
  NativeState state;
  uint32_t first_vertex, vertex_count;
};

// Renders `passes` of the case's scene on the machine (cleared, loaded, one run() per
// pass, stored) and natively in one render pass, and compares. `one_run`: the passes
// (of one shader) go through the machine as one run of their states instead, a
// records::kStateFragmentState command in the streams before each pass whose state
// differs from the one in force (equal states share an index).
void render_and_compare(const TexCase& tc, const std::vector<Pass>& passes, bool one_run = false);

// The app's own resources the tinted shader reads: a uniform buffer in set 0 and 16 bytes
// of push constants, for FRAGMENT and COMPUTE (the layer adds COMPUTE to the app's layouts).
struct AppResources {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkPushConstantRange push{};
  float push_values[4] = {1.0f, 0.8f, 1.5f, 0.7f};
};
AppResources make_app_resources(harness::GpuContext& ctx);

// Pieces the input tests use too. append_geometry: the data's triangles (scene_vertices
// layout) through the CPU geometry stage into `d`, between its begin_pass() and end_pass().
void append_geometry(const std::vector<float>& data, const shader::FragmentOutputLayout& out, uint32_t width,
                     uint32_t height, distribution::Distributor& d);
gpu::DeviceContext device_context(harness::GpuContext& ctx);
machine::FragmentMachineConfig machine_config(const TexCase& tc);
// The translated shader's pipeline: the machine's set at 0, or at 1 after the app's set
// when `app` is given (its bind_app_resources then binds the set and push constants).
machine::TextureShader make_shader(harness::GpuContext& ctx, const gpu::DeviceContext& dc,
                                   const machine::FragmentMachine& machine, Shader which,
                                   const AppResources* app = nullptr);
std::vector<float> scene_vertices(const TexCase& tc);
std::vector<uint32_t> fragment_shader_spirv(Shader which);  // the shader's SPIR-V
// Two draws of `vertices` (BarrierR and a state broadcast between) in one distributor pass.
void run_geometry(const std::vector<float>& vertices, const shader::FragmentOutputLayout& out, uint32_t width,
                  uint32_t height, distribution::Distributor& d);

}  // namespace pom::texture_test
