// Renders one planned render pass (render_pass_plan.h) on the Pomegranate machine,
// synchronously on the application's queue (DESIGN.md section 2):
//   1. the driver runs the pass's begin and end commands with no draw between them, so
//      loadOp, clears and the layout transitions are exactly the driver's; the
//      attachments are then copied into the fragment machine's image buffers and loaded
//      into the fragment processors' memory;
//   2. per draw: vertex shading (compute), the CPU geometry stage and distribution
//      processor, then the fragment machine's rounds until its rings are drained; for a
//      parallel submit's merged pass, each context's geometry on its own thread and the
//      contexts' blocks in the order the sequencer chooses at block granularity
//      (context_geometry.h, parallel_draws.h, docs/parallel-api.md);
//   3. the fragment memory is displayed back into the attachments, which end in the
//      layout the pass leaves them in.
// Until step 3 the attachments hold what the driver's begin/end left, so a problem found
// in steps 1-2 (a shader the translator refuses, a geometry status) is reported as
// `unsupported` and the caller replays the whole pass through the driver instead.
#pragma once

#include <vulkan/vulkan.h>

#include <string>

#include "expansion/render_pass_plan.h"

namespace pom {
struct DeviceState;
struct MergedPassInfo;  // parallel/merged_pass.h
}

namespace pom::expansion {

class PomegranateDevice;

// Checks what can be checked without the GPU (every draw's pipeline translates); empty
// when the pass can be rendered, else the reason.
std::string prepare_render_pass(PomegranateDevice& machine, const RenderPassPlan& plan);

// VK_SUCCESS: rendered. Otherwise either *unsupported is set (nothing visible was
// changed beyond the driver's own begin/end: replay the pass through the driver) or a
// Vulkan error is returned.
VkResult execute_render_pass(DeviceState& device, PomegranateDevice& machine, VkQueue queue,
                             const RenderPassPlan& plan, std::string* unsupported,
                             const MergedPassInfo* merged_pass = nullptr);

}  // namespace pom::expansion
