// Submit-time expansion (DESIGN.md section 2): in pomegranate mode each application
// command buffer is cut into segments, command ranges the driver executes (replayed as
// captured) and render passes the layer renders itself (planned, render_pass_plan.h).
// A command buffer with at least one such pass is executed synchronously on the queue,
// segment after segment; every native segment after the first starts by re-recording the
// state commands recorded before it (bindings and dynamic state persist through a
// command buffer, but not into the next one the layer submits).
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <vector>

#include "commands.gen.h"
#include "expansion/render_pass_plan.h"

namespace pom {
struct DeviceState;
struct CommandBufferState;
}

namespace pom::expansion {

class PomegranateDevice;

struct Segment {
  const CommandHeader* first = nullptr;  // the range [first, end) of the captured list
  const CommandHeader* end = nullptr;    // nullptr: to the end of the list
  std::shared_ptr<const RenderPassPlan> plan;  // set: a render pass the layer renders
};

struct SegmentedCommandBuffer {
  const CommandBufferState* state = nullptr;
  std::vector<Segment> segments;
  bool has_layer_passes = false;
};

// The device's machine, created on first use; nullptr (logged once) when it cannot be.
PomegranateDevice* pomegranate_device(DeviceState& device);

// Cuts `cb` into segments, planning every render pass; passes the layer cannot render
// stay in native segments, with their reason logged once.
void segment_command_buffer(DeviceState& device, PomegranateDevice& machine, const CommandBufferState& cb,
                            SegmentedCommandBuffer* out);

// Executes the segments in order on `queue` and waits for them. Caller holds
// machine.mutex() and the device's submit mutex.
VkResult execute_segments(DeviceState& device, PomegranateDevice& machine, VkQueue queue,
                          const SegmentedCommandBuffer& cb);

}  // namespace pom::expansion
