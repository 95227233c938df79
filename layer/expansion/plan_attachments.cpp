// Attachments of a render pass or of dynamic rendering, resolved to image subresources
// (plan_attachments.h). The limits here are those of the first executor: one colour
// attachment of an 8-bit UNORM RGBA format, an optional D32_SFLOAT depth attachment, one
// sample, one layer, one subpass, nothing resolved, read as input or preserved.
#include "expansion/plan_attachments.h"

#include <algorithm>

#include "tracking/formats.h"
#include "tracking/object_tracker.h"
#include "tracking/pnext_chain.h"

namespace pom {
namespace {

constexpr uint32_t kMaxFramebufferSize = 4096;

bool supported_color_format(VkFormat f) { return f == VK_FORMAT_R8G8B8A8_UNORM || f == VK_FORMAT_B8G8R8A8_UNORM; }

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
  return "colour attachment format " + number(f) + " (only R8G8B8A8_UNORM and B8G8R8A8_UNORM)";
}

std::string check_depth_format(VkFormat f) {
  if (format_has_stencil(f)) return "a stencil attachment format (" + number(f) + ")";
  if (f != VK_FORMAT_D32_SFLOAT) return "depth attachment format " + number(f) + " (only D32_SFLOAT)";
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
  out.aspect = depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
  out.load_op = desc.load_op;
  out.store_op = desc.store_op;
  // pClearValues only needs entries up to the last attachment that is cleared.
  if (ref.attachment < begin.clearValueCount && begin.pClearValues) out.clear_value = begin.pClearValues[ref.attachment];
  out.initial_layout = desc.initial_layout;
  out.subpass_layout = ref.layout;
  out.final_layout = desc.final_layout;
  return "";
}

std::string plan_render_pass(const ObjectTracker& objects, const VkRenderPassBeginInfo& begin,
                             VkSubpassContents contents, RenderPassPlan& plan) {
  if (contents != VK_SUBPASS_CONTENTS_INLINE) return "secondary command buffers (contents not INLINE)";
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
  if (sub.colors.size() != 1 || sub.colors[0].attachment == VK_ATTACHMENT_UNUSED)
    return number(sub.colors.size()) + " colour attachments (only 1)";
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
  PlannedAttachment color;
  reason = render_pass_attachment(objects, *pass, sub.colors[0], views, begin, false, color);
  if (!reason.empty()) return reason;
  plan.color_attachments.push_back(color);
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
  out.aspect = depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
  out.load_op = info.loadOp;
  out.store_op = info.storeOp;
  out.clear_value = info.clearValue;
  out.initial_layout = out.subpass_layout = out.final_layout = info.imageLayout;
  return "";
}

std::string plan_rendering(const ObjectTracker& objects, const VkRenderingInfo& info, RenderPassPlan& plan) {
  plan.dynamic_rendering = true;
  plan.render_area = info.renderArea;
  if (info.flags & VK_RENDERING_CONTENTS_SECONDARY_COMMAND_BUFFERS_BIT)
    return "secondary command buffers (VK_RENDERING_CONTENTS_SECONDARY_COMMAND_BUFFERS_BIT)";
  if (info.flags & (VK_RENDERING_SUSPENDING_BIT | VK_RENDERING_RESUMING_BIT)) return "suspended or resumed rendering";
  if (info.pNext) return "a rendering info extension (device group, shading rate or density map attachment, ...)";
  if (info.viewMask != 0) return "multiview";
  if (info.layerCount != 1) return "rendering " + number(info.layerCount) + " layers (only 1)";
  if (info.colorAttachmentCount != 1 || info.pColorAttachments[0].imageView == VK_NULL_HANDLE)
    return number(info.colorAttachmentCount) + " colour attachments (only 1)";
  if (info.pStencilAttachment && info.pStencilAttachment->imageView != VK_NULL_HANDLE) return "a stencil attachment";

  PlannedAttachment color;
  std::string reason = rendering_attachment(objects, info.pColorAttachments[0], false, color);
  if (!reason.empty()) return reason;
  plan.color_attachments.push_back(color);
  // Without a framebuffer, the extent rendering may reach is the smallest attachment's.
  plan.framebuffer_width = color.mip_extent.width;
  plan.framebuffer_height = color.mip_extent.height;
  if (info.pDepthAttachment && info.pDepthAttachment->imageView != VK_NULL_HANDLE) {
    PlannedAttachment depth;
    reason = rendering_attachment(objects, *info.pDepthAttachment, true, depth);
    if (!reason.empty()) return reason;
    plan.depth_attachment = depth;
    plan.framebuffer_width = std::min(plan.framebuffer_width, depth.mip_extent.width);
    plan.framebuffer_height = std::min(plan.framebuffer_height, depth.mip_extent.height);
  }
  return check_extent(plan.framebuffer_width, plan.framebuffer_height);
}

}  // namespace

std::string plan_attachments(const ObjectTracker& objects, RenderPassPlan& plan) {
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

}  // namespace pom
