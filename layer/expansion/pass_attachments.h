// The attachments of a render pass the layer renders, in and out of the fragment machine:
// copied from the images into the machine's image buffer and loaded into fragment memory
// before the draws, stored and copied back after them (the display step), and the
// driver's own vkCmdClearAttachments between a store and a load in the middle of a pass.
// Between the copies an attachment waits in the layout the pass expects at its begin (so
// that a fallback can replay the pass through the driver), or in its final layout when
// the pass begins from UNDEFINED.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "expansion/render_pass_plan.h"
#include "machine/fragment_machine.h"
#include "vulkan/device_context.h"

namespace pom {
struct DeviceState;
}

namespace pom::expansion {

class PomegranateDevice;

// Every aspect of every attachment of the plan with the region of the machine's image
// buffer that mirrors it (depth and stencil are copied separately), and whether the
// pass's load and its final store move it at all: an aspect is stored only with
// STORE_OP_STORE (after DONT_CARE or NONE its contents are undefined, or unchanged), and
// not loaded when the pass neither reads it (no draw tests it; a colour attachment's
// pixels are only read to blend into themselves) nor stores it, with LOAD_OP_DONT_CARE.
struct MirroredAttachment {
  const PlannedAttachment* attachment;
  VkImageAspectFlags aspect;
  VkDeviceSize offset;
  bool loaded = true;
  bool stored = true;
};

std::vector<MirroredAttachment> mirrored(const RenderPassPlan& plan, const machine::FragmentMachine& m);
// mirrored()'s entry for one aspect of one attachment.
MirroredAttachment mirror_aspect(const RenderPassPlan& plan, const PlannedAttachment& a, VkImageAspectFlags aspect,
                                 VkDeviceSize offset);

// The same aspects, every one loaded and stored (the store and load around a mid-pass
// clear, which the driver applies to the images themselves).
std::vector<MirroredAttachment> moving_everything(std::vector<MirroredAttachment> attachments);

// The attachments into the machine: copied out of the images (which leave their final
// layout, or the waiting one) into the image buffer, then loaded into fragment memory.
// `cleared`: the pass's begin was just replayed, so the aspects cleared_whole() says are
// clear: one texel of each is copied and loaded into every pixel (the driver's clear
// bits, without moving the image). Aspects not `loaded` are neither copied nor loaded.
VkResult record_attachments_to_machine(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const RenderPassPlan& plan,
                                       const std::vector<MirroredAttachment>& attachments, machine::FragmentMachine& m,
                                       bool from_final_layout, bool cleared = false);

// Whether the pass's begin clears aspect `aspect` of attachment `a` over the whole
// framebuffer (its load op CLEAR, the render area the framebuffer).
bool cleared_whole(const RenderPassPlan& plan, const PlannedAttachment& a, VkImageAspectFlags aspect);

// Fragment memory back into the attachments (the aspects `stored`), which end in their
// final layouts (the pass's end) or in the waiting one (a clear in the middle of the pass).
VkResult record_machine_to_attachments(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const RenderPassPlan& plan,
                                       const std::vector<MirroredAttachment>& attachments, machine::FragmentMachine& m,
                                       bool to_final_layout);

// vkCmdClearAttachments in the middle of a layer-rendered pass, by the driver on the
// attachments themselves (its arithmetic, exactly): a store of fragment memory, the
// clear in a driver render pass, a load back; submitted and waited for.
VkResult run_clear(DeviceState& device, PomegranateDevice& pd, const RenderPassPlan& plan,
                   const std::vector<MirroredAttachment>& attachments, machine::FragmentMachine& m,
                   const CmdClearAttachments& clear);

}  // namespace pom::expansion
