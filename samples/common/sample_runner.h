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
};

using SceneFactory =
    std::function<std::unique_ptr<Scene>(const VulkanContext&, const OffscreenTarget&, const CommonOptions&)>;

// Returns main()'s exit status; prints errors (SampleError and others) to stderr.
int run_sample(int argc, char** argv, OptionParser& parser, const SceneFactory& make_scene);

}  // namespace pom::samples
