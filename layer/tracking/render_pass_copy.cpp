// The two render pass create infos, converted to RenderPassState (render_pass_copy.h).
// Extensions the planner does not interpret set has_extensions, so the planner can name
// them as the reason instead of rendering something else than the driver would.
#include "tracking/render_pass_copy.h"

#include "tracking/pnext_chain.h"

namespace pom {
namespace {

RenderPassState::Reference reference(const VkAttachmentReference& r) {
  return {r.attachment, r.layout, 0};
}

RenderPassState::Reference reference(const VkAttachmentReference2& r) {
  return {r.attachment, r.layout, r.aspectMask};
}

template <typename Ref>
std::vector<RenderPassState::Reference> references(const Ref* refs, uint32_t count) {
  std::vector<RenderPassState::Reference> out;
  if (!refs) return out;
  for (uint32_t i = 0; i < count; ++i) out.push_back(reference(refs[i]));
  return out;
}

// The parts VkSubpassDescription and VkSubpassDescription2 share.
template <typename Description>
RenderPassState::Subpass subpass(const Description& d) {
  RenderPassState::Subpass s;
  s.flags = d.flags;
  s.bind_point = d.pipelineBindPoint;
  s.inputs = references(d.pInputAttachments, d.inputAttachmentCount);
  s.colors = references(d.pColorAttachments, d.colorAttachmentCount);
  s.resolves = references(d.pResolveAttachments, d.colorAttachmentCount);
  if (d.pDepthStencilAttachment) s.depth_stencil = reference(*d.pDepthStencilAttachment);
  if (d.pPreserveAttachments)
    s.preserves.assign(d.pPreserveAttachments, d.pPreserveAttachments + d.preserveAttachmentCount);
  return s;
}

template <typename Description>
RenderPassState::Attachment attachment(const Description& a) {
  RenderPassState::Attachment out;
  out.flags = a.flags;
  out.format = a.format;
  out.samples = a.samples;
  out.load_op = a.loadOp;
  out.store_op = a.storeOp;
  out.stencil_load_op = a.stencilLoadOp;
  out.stencil_store_op = a.stencilStoreOp;
  out.initial_layout = a.initialLayout;
  out.final_layout = a.finalLayout;
  return out;
}

}  // namespace

std::shared_ptr<const RenderPassState> copy_render_pass(const VkRenderPassCreateInfo& info) {
  auto pass = std::make_shared<RenderPassState>();
  pass->flags = info.flags;
  for (uint32_t i = 0; i < info.attachmentCount; ++i) pass->attachments.push_back(attachment(info.pAttachments[i]));
  for (uint32_t i = 0; i < info.subpassCount; ++i) pass->subpasses.push_back(subpass(info.pSubpasses[i]));
  pass->dependency_count = info.dependencyCount;
  if (auto* multiview = find_in_chain<VkRenderPassMultiviewCreateInfo>(
          info.pNext, VK_STRUCTURE_TYPE_RENDER_PASS_MULTIVIEW_CREATE_INFO)) {
    for (uint32_t i = 0; i < multiview->subpassCount && i < pass->subpasses.size(); ++i) {
      pass->subpasses[i].view_mask = multiview->pViewMasks[i];
      pass->multiview |= multiview->pViewMasks[i] != 0;
    }
  }
  pass->has_extensions = chain_has_other_than(info.pNext, {VK_STRUCTURE_TYPE_RENDER_PASS_MULTIVIEW_CREATE_INFO});
  return pass;
}

std::shared_ptr<const RenderPassState> copy_render_pass2(const VkRenderPassCreateInfo2& info) {
  auto pass = std::make_shared<RenderPassState>();
  pass->flags = info.flags;
  for (uint32_t i = 0; i < info.attachmentCount; ++i) {
    pass->attachments.push_back(attachment(info.pAttachments[i]));
    // Separate stencil layouts (VkAttachmentDescriptionStencilLayout) only concern stencil,
    // which the planner refuses anyway.
  }
  for (uint32_t i = 0; i < info.subpassCount; ++i) {
    const VkSubpassDescription2& d = info.pSubpasses[i];
    RenderPassState::Subpass s = subpass(d);
    s.view_mask = d.viewMask;
    pass->multiview |= d.viewMask != 0;
    s.has_extensions = d.pNext != nullptr;  // depth/stencil resolve, shading rate attachment, ...
    pass->subpasses.push_back(std::move(s));
  }
  pass->dependency_count = info.dependencyCount;
  pass->has_extensions = info.pNext != nullptr;
  return pass;
}

}  // namespace pom
