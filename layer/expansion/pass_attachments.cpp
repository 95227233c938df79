// The attachments of a layer-rendered render pass in and out of the fragment machine, and
// the driver's vkCmdClearAttachments between them (pass_attachments.h).
#include "expansion/pass_attachments.h"

#include <algorithm>

#include "expansion/pomegranate_device.h"
#include "layer_state.h"

namespace pom::expansion {
namespace {

// The attachment region the machine's image buffers mirror: the framebuffer from (0, 0),
// within the attachment's mip level.
VkBufferImageCopy attachment_region(const RenderPassPlan& plan, const PlannedAttachment& a, VkImageAspectFlags aspect,
                                    VkDeviceSize buffer_offset) {
  VkBufferImageCopy region{};
  region.bufferOffset = buffer_offset;
  region.bufferRowLength = plan.framebuffer_width;
  region.bufferImageHeight = plan.framebuffer_height;
  region.imageSubresource = {aspect, a.mip_level, a.base_array_layer, 1};
  region.imageExtent = {std::min(plan.framebuffer_width, a.mip_extent.width),
                        std::min(plan.framebuffer_height, a.mip_extent.height), 1};
  return region;
}

// A full barrier with a layout change: these are a few barriers per pass, so precision
// about stages buys nothing.
void record_layout_change(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const PlannedAttachment& a,
                          VkImageLayout from, VkImageLayout to) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  b.dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = a.image;
  b.subresourceRange = {a.aspect, a.mip_level, 1, a.base_array_layer, 1};
  ctx.vk.CmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0,
                            nullptr, 0, nullptr, 1, &b);
}

// Between the load copy and the store copy an attachment waits in the layout the pass
// expects at its begin (so that a fallback can replay the pass through the driver), or in
// its final layout when the pass begins from UNDEFINED.
VkImageLayout waiting_layout(const PlannedAttachment& a) {
  return a.initial_layout != VK_IMAGE_LAYOUT_UNDEFINED ? a.initial_layout : a.final_layout;
}

// The objects of a driver render pass that only runs a vkCmdClearAttachments on the
// plan's attachments: LOAD / STORE, waiting_layout() before and after, GENERAL inside.
struct ClearPass {
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  void destroy(DeviceState& device) {
    if (framebuffer) device.dispatch.DestroyFramebuffer(device.handle, framebuffer, nullptr);
    if (render_pass) device.dispatch.DestroyRenderPass(device.handle, render_pass, nullptr);
    *this = {};
  }
};

VkResult create_clear_pass(DeviceState& device, const RenderPassPlan& plan, ClearPass* out) {
  std::vector<const PlannedAttachment*> all;
  for (const PlannedAttachment& c : plan.color_attachments) all.push_back(&c);
  if (plan.depth_attachment) all.push_back(&*plan.depth_attachment);
  std::vector<VkAttachmentDescription> descriptions;
  std::vector<VkImageView> views;
  for (const PlannedAttachment* a : all) {
    VkAttachmentDescription d{};
    d.format = a->format;
    d.samples = VK_SAMPLE_COUNT_1_BIT;
    d.loadOp = d.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    d.storeOp = d.stencilStoreOp = VK_ATTACHMENT_STORE_OP_STORE;
    d.initialLayout = d.finalLayout = waiting_layout(*a);
    descriptions.push_back(d);
    views.push_back(a->view);
  }
  std::vector<VkAttachmentReference> colors;
  for (uint32_t c = 0; c < plan.color_attachments.size(); ++c) colors.push_back({c, VK_IMAGE_LAYOUT_GENERAL});
  VkAttachmentReference depth{static_cast<uint32_t>(colors.size()), VK_IMAGE_LAYOUT_GENERAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = static_cast<uint32_t>(colors.size());
  subpass.pColorAttachments = colors.data();
  subpass.pDepthStencilAttachment = plan.depth_attachment ? &depth : nullptr;
  // The copies before and after are separated from the pass by the barriers around them;
  // these dependencies order the pass's attachment access against them too.
  VkSubpassDependency dependencies[2]{};
  dependencies[0] = {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT,
                     VK_ACCESS_MEMORY_WRITE_BIT, VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT, 0};
  dependencies[1] = {0, VK_SUBPASS_EXTERNAL, VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                     VK_ACCESS_MEMORY_WRITE_BIT, VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT, 0};
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = static_cast<uint32_t>(descriptions.size());
  info.pAttachments = descriptions.data();
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 2;
  info.pDependencies = dependencies;
  VkResult r = device.dispatch.CreateRenderPass(device.handle, &info, nullptr, &out->render_pass);
  if (r != VK_SUCCESS) return r;
  VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb.renderPass = out->render_pass;
  fb.attachmentCount = static_cast<uint32_t>(views.size());
  fb.pAttachments = views.data();
  fb.width = plan.framebuffer_width;
  fb.height = plan.framebuffer_height;
  fb.layers = 1;
  return device.dispatch.CreateFramebuffer(device.handle, &fb, nullptr, &out->framebuffer);
}

VkAttachmentLoadOp load_op_of(const PlannedAttachment& a, VkImageAspectFlags aspect) {
  return aspect == VK_IMAGE_ASPECT_STENCIL_BIT ? a.stencil_load_op : a.load_op;
}

VkAttachmentStoreOp store_op_of(const PlannedAttachment& a, VkImageAspectFlags aspect) {
  return aspect == VK_IMAGE_ASPECT_STENCIL_BIT ? a.stencil_store_op : a.store_op;
}

// Whether a draw of the pass reads the aspect's old values into what it keeps: the depth
// and depth bounds tests read depth, the stencil test stencil (writes need the test on).
// Colour is read only to blend or logic-op into the same pixel's colour.
bool read_by_draws(const RenderPassPlan& plan, VkImageAspectFlags aspect) {
  if (aspect == VK_IMAGE_ASPECT_COLOR_BIT) return false;
  for (const PlannedDraw& d : plan.draws) {
    if (!d.state.depth_stencil_present) continue;
    const VkPipelineDepthStencilStateCreateInfo& ds = d.state.depth_stencil;
    if (aspect == VK_IMAGE_ASPECT_DEPTH_BIT && (ds.depthTestEnable || ds.depthBoundsTestEnable)) return true;
    if (aspect == VK_IMAGE_ASPECT_STENCIL_BIT && ds.stencilTestEnable) return true;
  }
  return false;
}

uint32_t region_mask(const std::vector<MirroredAttachment>& attachments, bool MirroredAttachment::*moved) {
  uint32_t mask = 0;
  for (size_t i = 0; i < attachments.size(); ++i)
    if (attachments[i].*moved) mask |= 1u << i;
  return mask;
}

}  // namespace

MirroredAttachment mirror_aspect(const RenderPassPlan& plan, const PlannedAttachment& a, VkImageAspectFlags aspect,
                                 VkDeviceSize offset) {
  MirroredAttachment m{&a, aspect, offset};
  m.stored = store_op_of(a, aspect) == VK_ATTACHMENT_STORE_OP_STORE;
  m.loaded = m.stored || load_op_of(a, aspect) != VK_ATTACHMENT_LOAD_OP_DONT_CARE || read_by_draws(plan, aspect);
  return m;
}

std::vector<MirroredAttachment> mirrored(const RenderPassPlan& plan, const machine::FragmentMachine& m) {
  std::vector<MirroredAttachment> out;
  for (uint32_t c = 0; c < plan.color_attachments.size(); ++c)
    out.push_back(mirror_aspect(plan, plan.color_attachments[c], VK_IMAGE_ASPECT_COLOR_BIT, m.color_image(c).offset));
  if (plan.depth_attachment) {
    if (plan.depth_attachment->aspect & VK_IMAGE_ASPECT_DEPTH_BIT)
      out.push_back(mirror_aspect(plan, *plan.depth_attachment, VK_IMAGE_ASPECT_DEPTH_BIT, m.depth_image().offset));
    if (plan.depth_attachment->aspect & VK_IMAGE_ASPECT_STENCIL_BIT)
      out.push_back(mirror_aspect(plan, *plan.depth_attachment, VK_IMAGE_ASPECT_STENCIL_BIT, m.stencil_image().offset));
  }
  return out;
}

std::vector<MirroredAttachment> moving_everything(std::vector<MirroredAttachment> attachments) {
  for (MirroredAttachment& a : attachments) a.loaded = a.stored = true;
  return attachments;
}

bool cleared_whole(const RenderPassPlan& plan, const PlannedAttachment& a, VkImageAspectFlags aspect) {
  return load_op_of(a, aspect) == VK_ATTACHMENT_LOAD_OP_CLEAR &&
         plan.render_area.offset.x == 0 && plan.render_area.offset.y == 0 &&
         plan.render_area.extent.width >= plan.framebuffer_width &&
         plan.render_area.extent.height >= plan.framebuffer_height;
}

VkResult record_attachments_to_machine(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const RenderPassPlan& plan,
                                       const std::vector<MirroredAttachment>& attachments, machine::FragmentMachine& m,
                                       bool from_final_layout, bool cleared) {
  uint32_t fill_regions = 0;  // bit i: attachments[i]'s region is one texel, loaded into every pixel
  // Aspects of one attachment are adjacent: one layout change around all of them.
  for (size_t i = 0; i < attachments.size(); ++i) {
    const MirroredAttachment& a = attachments[i];
    const VkImageLayout from = from_final_layout ? a.attachment->final_layout : waiting_layout(*a.attachment);
    if (i == 0 || attachments[i - 1].attachment != a.attachment)
      record_layout_change(ctx, cmd, *a.attachment, from, VK_IMAGE_LAYOUT_GENERAL);
    VkBufferImageCopy region = attachment_region(plan, *a.attachment, a.aspect, a.offset);
    if (cleared && cleared_whole(plan, *a.attachment, a.aspect)) {
      region.imageExtent = {1, 1, 1};  // every texel holds the clear's bits
      fill_regions |= 1u << i;
    }
    if (a.loaded)
      ctx.vk.CmdCopyImageToBuffer(cmd, a.attachment->image, VK_IMAGE_LAYOUT_GENERAL, m.image_buffer(), 1, &region);
    if (i + 1 == attachments.size() || attachments[i + 1].attachment != a.attachment)
      record_layout_change(ctx, cmd, *a.attachment, VK_IMAGE_LAYOUT_GENERAL, waiting_layout(*a.attachment));
  }
  return m.record_load(cmd, fill_regions, region_mask(attachments, &MirroredAttachment::loaded));
}

VkResult record_machine_to_attachments(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const RenderPassPlan& plan,
                                       const std::vector<MirroredAttachment>& attachments, machine::FragmentMachine& m,
                                       bool to_final_layout) {
  const VkResult r = m.record_store(cmd, region_mask(attachments, &MirroredAttachment::stored));
  if (r != VK_SUCCESS) return r;
  for (size_t i = 0; i < attachments.size(); ++i) {
    const MirroredAttachment& a = attachments[i];
    const VkBufferImageCopy region = attachment_region(plan, *a.attachment, a.aspect, a.offset);
    if (i == 0 || attachments[i - 1].attachment != a.attachment)
      record_layout_change(ctx, cmd, *a.attachment, waiting_layout(*a.attachment), VK_IMAGE_LAYOUT_GENERAL);
    if (a.stored)
      ctx.vk.CmdCopyBufferToImage(cmd, m.image_buffer(), a.attachment->image, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
    if (i + 1 == attachments.size() || attachments[i + 1].attachment != a.attachment)
      record_layout_change(ctx, cmd, *a.attachment, VK_IMAGE_LAYOUT_GENERAL,
                           to_final_layout ? a.attachment->final_layout : waiting_layout(*a.attachment));
  }
  return VK_SUCCESS;
}

VkResult run_clear(DeviceState& device, PomegranateDevice& pd, const RenderPassPlan& plan,
                   const std::vector<MirroredAttachment>& attachments, machine::FragmentMachine& m,
                   const CmdClearAttachments& clear) {
  gpu::DeviceContext& ctx = pd.context();
  ClearPass pass;
  VkResult r = create_clear_pass(device, plan, &pass);
  if (r == VK_SUCCESS) r = pd.runner().begin();
  if (r != VK_SUCCESS) {
    pass.destroy(device);
    return r;
  }
  VkCommandBuffer cmd = pd.runner().cmd();
  const std::vector<MirroredAttachment> everything = moving_everything(attachments);
  r = record_machine_to_attachments(ctx, cmd, plan, everything, m, false);
  if (r != VK_SUCCESS) {
    pass.destroy(device);
    return r;
  }
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = pass.render_pass;
  begin.framebuffer = pass.framebuffer;
  begin.renderArea = plan.render_area;
  device.dispatch.commands.CmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  device.dispatch.commands.CmdClearAttachments(cmd, clear.attachmentCount, clear.pAttachments, clear.rectCount,
                                               clear.pRects);
  device.dispatch.commands.CmdEndRenderPass(cmd);
  r = record_attachments_to_machine(ctx, cmd, plan, everything, m, false);
  if (r == VK_SUCCESS) r = pd.runner().submit_and_wait();
  pass.destroy(device);
  return r;
}

}  // namespace pom::expansion
