// The frame loop every sample shares: parse the options, create the context and the
// offscreen target, let the sample build its scene, record the frame's command buffer
// once (one render pass: the scene's draws between begin and end), submit it --frames
// times and time each, read the last frame back into the PNG, optionally count fragments
// with an occlusion query, and print the paper-Table-1-style report:
//
//   scene      March
//   input      64^3 volume, 12^3-voxel subcubes (216 drawn)
//   output     256 x 256
//   triangles  61234            (per frame, all passes)
//   fragments  1234567          (per frame, CPU scan conversion)
//   frame      12.3 ms          (median of N; first ..., min ...)
//   contexts   1                (graphics contexts recording the frame)
//
// With --contexts N (N >= 2) the frame is recorded by N application threads, each into
// its own command buffer from its own command pool (one graphics context each, as in the
// paper's section 5), and submitted in one vkQueueSubmit with
// VkParallelContextsSubmitInfoPOM (VK_POMEGRANATE_parallel_api). The scene's work items
// (Scene::parallel_items: one draw each, in the serial order) go round-robin to the
// contexts, item k to context k mod N, and graphics semaphores make the serial order a
// total order: context c owns semaphore c (context 0's starts at 1, the others at 0);
// item k is preceded by P(semaphore k mod N) and followed by V(semaphore (k+1) mod N),
// so item k+1 waits for item k. The only interleaving the constraints allow is the serial
// one, which is why the image equals the single-threaded rendering exactly. Every context
// begins the same render pass on the same framebuffer; the first context's begin clears.
//
// The report lines start with the row name and a value, so tests can read them.
#pragma once

#include "sample_options.h"

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace pom::samples {

class OffscreenTarget;
class VulkanContext;

struct SceneFigures {
  std::string scene;  // March, Nurbs, Tex3D
  std::string input;  // e.g. "64^3 volume"
  uint64_t triangles = 0;
  uint64_t fragments = 0;          // FragmentCounter's count for one frame
  uint64_t clipped_triangles = 0;  // triangles the CPU count left out (should be 0)
};

class Scene {
 public:
  virtual ~Scene() = default;
  virtual SceneFigures figures() const = 0;
  virtual std::array<float, 4> clear_color() const = 0;
  // Records the draws of one frame inside the render pass (viewport and scissor are set).
  // `counting`: for the occlusion-query pass, which must see every rasterized fragment
  // (a depth-tested scene binds pipelines without the depth test).
  virtual void record(VkCommandBuffer cmd, bool counting) const = 0;

  // The parallel mode (--contexts): the frame's draws as work items, in the serial order
  // of record(cmd, false). 0: the scene has no parallel mode.
  virtual size_t parallel_items() const { return 0; }
  // A context's own state (pipeline, descriptor sets, vertex/index buffers), recorded once
  // after its render-pass begin: each context sees only the state it recorded.
  virtual void record_context_state(VkCommandBuffer) const {}
  // Item `item`'s draw, with whatever per-item state it needs (push constants).
  // Called from the contexts' recording threads at once: must not modify the scene.
  virtual void record_item(VkCommandBuffer, size_t /*item*/) const {}
};

using SceneFactory =
    std::function<std::unique_ptr<Scene>(const VulkanContext&, const OffscreenTarget&, const CommonOptions&)>;

// Returns main()'s exit status; prints errors (SampleError and others) to stderr.
int run_sample(int argc, char** argv, OptionParser& parser, const SceneFactory& make_scene);

}  // namespace pom::samples
