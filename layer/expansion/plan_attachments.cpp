// Attachments of a render pass or of dynamic rendering, resolved to image subresources
// (plan_attachments.h). The limits here are those of the executor: 0 to 8 colour
// attachments of the fragment machine's formats (machine/fragment_state.h), a
// depth/stencil attachment (D16, D32, D24S8, X8_D24, D32S8, S8; required without colour
// attachments), one sample, one layer, one subpass, nothing resolved, read as input or
// preserved; not llvmpipe's linear-path framebuffer (a lone B8G8R8A8 UNORM target).
#include "expansion/plan_attachments.h"

#include <algorithm>

#include "tracking/formats.h"
#include "tracking/object_tracker.h"
#include "tracking/pnext_chain.h"

namespace pom {
namespace {

// An attachment in the feedback-loop layout may be sampled while it is rendered: the
// shader would read the image while the machine holds the attachment's newer values.
std::string feedback_loop_reason(VkImageLayout layout) {
  if (layout == VK_IMAGE_LAYOUT_ATTACHMENT_FEEDBACK_LOOP_OPTIMAL_EXT)
    return "an attachment in the feedback-loop layout (VK_EXT_attachment_feedback_loop_layout)";
  return "";
}

constexpr uint32_t kMaxFramebufferSize = 4096;

bool supported_color_format(VkFormat f) {
  switch (f) {
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R8_UNORM:
    case VK_FORMAT_R8G8_UNORM:
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32: return true;
    default: return false;
  }
}

bool supported_depth_format(VkFormat f) {
  return f == VK_FORMAT_D16_UNORM || f == VK_FORMAT_D32_SFLOAT || f == VK_FORMAT_D24_UNORM_S8_UINT ||
         f == VK_FORMAT_X8_D24_UNORM_PACK32 || f == VK_FORMAT_D32_SFLOAT_S8_UINT || f == VK_FORMAT_S8_UINT;
}

// The aspects a depth/stencil attachment of format `f` has.
VkImageAspectFlags depth_stencil_aspects(VkFormat f) {
  VkImageAspectFlags aspects = 0;
  if (format_has_depth(f)) aspects |= VK_IMAGE_ASPECT_DEPTH_BIT;
  if (format_has_stencil(f)) aspects |= VK_IMAGE_ASPECT_STENCIL_BIT;
  return aspects;
}

std::string number(uint64_t v) { return std::to_string(v); }

// Where `view` renders: its image, first mip level and first layer.
std::string resolve_view(const ObjectTracker& objects, VkImageView view, const char* what, PlannedAttachment& out) {
  auto v = objects.image_views.find(view);
  if (!v) return std::string("a ") + what + " image view the layer did not see created";
  auto image = objects.images.find(v->image);
  if (!image) return std::string("a ") + what + " image the layer did not see created";
  if (v->view_type != VK_IMAGE_VIEW_TYPE_2D && v->view_type != VK_IMAGE_VIEW_TYPE_2D_ARRAY)
    return std::string("a ") + what + " view of type " + number(v->view_type) + " (only 2D and 2D_ARRAY)";
  if (image->samples != VK_SAMPLE_COUNT_1_BIT) return std::string("a multisampled ") + what + " attachment";
  out.image = v->image;
  out.view = view;
  out.format = v->format;
  out.mip_level = v->range.baseMipLevel;
  out.base_array_layer = v->range.baseArrayLayer;
  out.layer_count = 1;
  out.mip_extent = {std::max(1u, image->extent.width >> out.mip_level),
                    std::max(1u, image->extent.height >> out.mip_level)};
  return "";
}

std::string check_color_format(VkFormat f) {
  if (supported_color_format(f)) return "";
  return "colour attachment format " + number(f) + " (not one of the fragment machine's formats)";
}

std::string check_depth_format(VkFormat f) {
  if (!supported_depth_format(f)) return "depth/stencil attachment format " + number(f) + " (only D16, D32, D24S8, X8_D24, D32S8, S8)";
  return "";
}

std::string check_extent(uint32_t width, uint32_t height) {
  if (width > kMaxFramebufferSize || height > kMaxFramebufferSize)
    return "a framebuffer of " + number(width) + "x" + number(height) + " (at most 4096x4096)";
  return "";
}

// One attachment of a VkRenderPass: the description and the subpass reference.
std::string render_pass_attachment(const ObjectTracker& objects, const RenderPassState& pass,
                                   const RenderPassState::Reference& ref, const std::vector<VkImageView>& views,
                                   const VkRenderPassBeginInfo& begin, bool depth, PlannedAttachment& out) {
  if (ref.attachment >= pass.attachments.size() || ref.attachment >= views.size())
    return "an attachment index beyond the framebuffer's attachments";
  const RenderPassState::Attachment& desc = pass.attachments[ref.attachment];
  if (desc.samples != VK_SAMPLE_COUNT_1_BIT) return "multisampled attachments";
  std::string reason = depth ? check_depth_format(desc.format) : check_color_format(desc.format);
  if (reason.empty()) reason = resolve_view(objects, views[ref.attachment], depth ? "depth" : "colour", out);
  if (!reason.empty()) return reason;
  out.aspect = depth ? depth_stencil_aspects(desc.format) : VkImageAspectFlags(VK_IMAGE_ASPECT_COLOR_BIT);
  out.load_op = desc.load_op;
  out.store_op = desc.store_op;
  out.stencil_load_op = desc.stencil_load_op;
  out.stencil_store_op = desc.stencil_store_op;
  // pClearValues only needs entries up to the last attachment that is cleared.
  if (ref.attachment < begin.clearValueCount && begin.pClearValues) out.clear_value = begin.pClearValues[ref.attachment];
  out.initial_layout = desc.initial_layout;
  out.subpass_layout = ref.layout;
  out.final_layout = desc.final_layout;
  return feedback_loop_reason(ref.layout);
}

std::string plan_render_pass(const ObjectTracker& objects, const VkRenderPassBeginInfo& begin,
                             VkSubpassContents contents, RenderPassPlan& plan) {
  // Inline or secondary contents alike: the planner walks the secondaries' commands.
  if (contents != VK_SUBPASS_CONTENTS_INLINE && contents != VK_SUBPASS_CONTENTS_SECONDARY_COMMAND_BUFFERS)
    return "subpass contents other than inline or secondary command buffers";
  if (chain_has_other_than(begin.pNext, {VK_STRUCTURE_TYPE_RENDER_PASS_ATTACHMENT_BEGIN_INFO}))
    return "a render pass begin extension (device group, sample locations, ...)";
  auto pass = objects.render_passes.find(begin.renderPass);
  if (!pass) return "a render pass the layer did not see created";
  auto fb = objects.framebuffers.find(begin.framebuffer);
  if (!fb) return "a framebuffer the layer did not see created";
  plan.render_pass = begin.renderPass;
  plan.framebuffer = begin.framebuffer;
  plan.render_area = begin.renderArea;
  plan.framebuffer_width = fb->width;
  plan.framebuffer_height = fb->height;

  if (pass->has_extensions) return "a render pass create extension (input attachment aspects, fragment density map)";
  if (pass->subpasses.size() != 1) return number(pass->subpasses.size()) + " subpasses (only 1)";
  if (pass->multiview) return "multiview";
  const RenderPassState::Subpass& sub = pass->subpasses[0];
  if (sub.has_extensions) return "a subpass extension (depth/stencil resolve, shading rate attachment, ...)";
  if (!sub.inputs.empty()) return "input attachments";
  for (const RenderPassState::Reference& r : sub.resolves)
    if (r.attachment != VK_ATTACHMENT_UNUSED) return "resolve attachments";
  if (!sub.preserves.empty()) return "preserve attachments";
  if (sub.colors.size() > 8) return number(sub.colors.size()) + " colour attachments (at most 8)";
  if (sub.colors.empty() && sub.depth_stencil.attachment == VK_ATTACHMENT_UNUSED)
    return "a subpass without attachments";
  for (const RenderPassState::Reference& r : sub.colors)
    if (r.attachment == VK_ATTACHMENT_UNUSED) return "an unused colour attachment reference";
  std::string reason = check_extent(fb->width, fb->height);
  if (!reason.empty()) return reason;
  if (fb->layers != 1) return "a framebuffer of " + number(fb->layers) + " layers (only 1)";

  std::vector<VkImageView> views = fb->attachments;
  if (fb->imageless) {
    auto* given = find_in_chain<VkRenderPassAttachmentBeginInfo>(begin.pNext,
                                                                 VK_STRUCTURE_TYPE_RENDER_PASS_ATTACHMENT_BEGIN_INFO);
    if (!given) return "an imageless framebuffer begun without its attachments";
    views.assign(given->pAttachments, given->pAttachments + given->attachmentCount);
  }
  for (const RenderPassState::Reference& r : sub.colors) {
    PlannedAttachment color;
    reason = render_pass_attachment(objects, *pass, r, views, begin, false, color);
    if (!reason.empty()) return reason;
    plan.color_attachments.push_back(color);
  }
  if (sub.depth_stencil.attachment != VK_ATTACHMENT_UNUSED) {
    PlannedAttachment depth;
    reason = render_pass_attachment(objects, *pass, sub.depth_stencil, views, begin, true, depth);
    if (!reason.empty()) return reason;
    plan.depth_attachment = depth;
  }
  return "";
}

// One attachment of dynamic rendering: imageLayout is the layout throughout.
std::string rendering_attachment(const ObjectTracker& objects, const VkRenderingAttachmentInfo& info, bool depth,
                                 PlannedAttachment& out) {
  if (info.resolveMode != VK_RESOLVE_MODE_NONE) return "resolve attachments";
  std::string reason = resolve_view(objects, info.imageView, depth ? "depth" : "colour", out);
  if (reason.empty()) reason = depth ? check_depth_format(out.format) : check_color_format(out.format);
  if (!reason.empty()) return reason;
  out.aspect = depth ? depth_stencil_aspects(out.format) : VkImageAspectFlags(VK_IMAGE_ASPECT_COLOR_BIT);
  out.load_op = info.loadOp;
  out.store_op = info.storeOp;
  out.clear_value = info.clearValue;
  out.initial_layout = out.subpass_layout = out.final_layout = info.imageLayout;
  return feedback_loop_reason(info.imageLayout);
}

std::string plan_rendering(const ObjectTracker& objects, const VkRenderingInfo& info, RenderPassPlan& plan) {
  plan.dynamic_rendering = true;
  plan.render_area = info.renderArea;
  if (info.flags & (VK_RENDERING_SUSPENDING_BIT | VK_RENDERING_RESUMING_BIT)) return "suspended or resumed rendering";
  if (info.pNext) return "a rendering info extension (device group, shading rate or density map attachment, ...)";
  if (info.viewMask != 0) return "multiview";
  if (info.layerCount != 1) return "rendering " + number(info.layerCount) + " layers (only 1)";
  if (info.colorAttachmentCount > 8) return number(info.colorAttachmentCount) + " colour attachments (at most 8)";
  const VkRenderingAttachmentInfo* depth_info =
      info.pDepthAttachment && info.pDepthAttachment->imageView != VK_NULL_HANDLE ? info.pDepthAttachment : nullptr;
  const VkRenderingAttachmentInfo* stencil_info =
      info.pStencilAttachment && info.pStencilAttachment->imageView != VK_NULL_HANDLE ? info.pStencilAttachment : nullptr;
  if (info.colorAttachmentCount == 0 && !depth_info && !stencil_info) return "rendering without attachments";
  // One depth/stencil image: the machine keeps both aspects of one attachment.
  if (depth_info && stencil_info && depth_info->imageView != stencil_info->imageView)
    return "depth and stencil attachments of different views";

  std::string reason;
  for (uint32_t c = 0; c < info.colorAttachmentCount; ++c) {
    if (info.pColorAttachments[c].imageView == VK_NULL_HANDLE) return "an unused colour attachment";
    PlannedAttachment color;
    reason = rendering_attachment(objects, info.pColorAttachments[c], false, color);
    if (!reason.empty()) return reason;
    plan.color_attachments.push_back(color);
    // Without a framebuffer, the extent rendering may reach is the smallest attachment's.
    plan.framebuffer_width = c == 0 ? color.mip_extent.width : std::min(plan.framebuffer_width, color.mip_extent.width);
    plan.framebuffer_height =
        c == 0 ? color.mip_extent.height : std::min(plan.framebuffer_height, color.mip_extent.height);
  }
  if (depth_info || stencil_info) {
    PlannedAttachment depth;
    reason = rendering_attachment(objects, depth_info ? *depth_info : *stencil_info, true, depth);
    if (!reason.empty()) return reason;
    // Each aspect's own ops; an aspect not attached keeps its bits (loaded and stored).
    depth.load_op = depth_info ? depth_info->loadOp : VK_ATTACHMENT_LOAD_OP_LOAD;
    depth.store_op = depth_info ? depth_info->storeOp : VK_ATTACHMENT_STORE_OP_STORE;
    depth.stencil_load_op = stencil_info ? stencil_info->loadOp : VK_ATTACHMENT_LOAD_OP_LOAD;
    depth.stencil_store_op = stencil_info ? stencil_info->storeOp : VK_ATTACHMENT_STORE_OP_STORE;
    plan.depth_attachment = depth;
    const bool first = plan.color_attachments.empty();
    plan.framebuffer_width = first ? depth.mip_extent.width : std::min(plan.framebuffer_width, depth.mip_extent.width);
    plan.framebuffer_height =
        first ? depth.mip_extent.height : std::min(plan.framebuffer_height, depth.mip_extent.height);
  }
  return check_extent(plan.framebuffer_width, plan.framebuffer_height);
}

// llvmpipe draws a framebuffer of one B8G8R8A8 UNORM colour buffer without depth/stencil
// (one sample) on its linear path where the shader and state allow (Mesa's lp_linear*.c,
// lp_rast_linear*.c, lp_state_fs_linear*.c): its own fixed-point interpolation and 8-bit
// blending, whose results differ from the general path's the machine reproduces (the
// fuzzer, issue 16 item 1). Which draws take it is not modelled yet, so such passes go to
// the driver.
std::string linear_path_refusal(const RenderPassPlan& plan) {
  if (plan.depth_attachment || plan.color_attachments.size() != 1) return "";
  if (plan.color_attachments[0].format != VK_FORMAT_B8G8R8A8_UNORM) return "";
  return "a single B8G8R8A8_UNORM colour attachment without depth/stencil, which llvmpipe may draw on its linear "
         "path (lp_linear*.c; its arithmetic is not reproduced)";
}

std::string plan_attachments_of(const ObjectTracker& objects, RenderPassPlan& plan) {
  const CommandHeader& begin = *plan.begin_command;
  switch (begin.type) {
    case CmdType::CmdBeginRenderPass: {
      auto& c = static_cast<const CmdBeginRenderPass&>(begin);
      return plan_render_pass(objects, *c.pRenderPassBegin, c.contents, plan);
    }
    case CmdType::CmdBeginRenderPass2: {
      auto& c = static_cast<const CmdBeginRenderPass2&>(begin);
      return plan_render_pass(objects, *c.pRenderPassBegin, c.pSubpassBeginInfo->contents, plan);
    }
    case CmdType::CmdBeginRendering:
      return plan_rendering(objects, *static_cast<const CmdBeginRendering&>(begin).pRenderingInfo, plan);
    default: return "not a render pass begin command";
  }
}

}  // namespace

std::string plan_attachments(const ObjectTracker& objects, RenderPassPlan& plan) {
  const std::string reason = plan_attachments_of(objects, plan);
  return reason.empty() ? linear_path_refusal(plan) : reason;
}

}  // namespace pom
