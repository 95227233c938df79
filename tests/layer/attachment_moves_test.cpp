// Which aspects a layer-rendered pass loads into the machine and stores back
// (expansion/pass_attachments.h mirror_aspect): stored only with STORE_OP_STORE; not
// loaded when DONT_CARE in, not stored, and not read by a draw's depth, depth bounds or
// stencil test; and cleared_whole per aspect (each aspect its own load op).
#include <gtest/gtest.h>

#include "expansion/pass_attachments.h"

namespace pomtest {
namespace {

using pom::PlannedAttachment;
using pom::PlannedDraw;
using pom::RenderPassPlan;
using pom::expansion::cleared_whole;
using pom::expansion::mirror_aspect;

PlannedAttachment attachment(VkAttachmentLoadOp load, VkAttachmentStoreOp store,
                             VkAttachmentLoadOp stencil_load = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                             VkAttachmentStoreOp stencil_store = VK_ATTACHMENT_STORE_OP_DONT_CARE) {
  PlannedAttachment a;
  a.load_op = load;
  a.store_op = store;
  a.stencil_load_op = stencil_load;
  a.stencil_store_op = stencil_store;
  return a;
}

// A plan of 64x48 whose one draw tests depth and/or stencil (or draws without a
// depth/stencil state).
RenderPassPlan plan_with_draw(bool depth_test, bool stencil_test, bool bounds_test = false, bool state = true) {
  RenderPassPlan plan;
  plan.framebuffer_width = 64;
  plan.framebuffer_height = 48;
  plan.render_area = {{0, 0}, {64, 48}};
  PlannedDraw draw;
  draw.state.depth_stencil_present = state;
  draw.state.depth_stencil.depthTestEnable = depth_test;
  draw.state.depth_stencil.stencilTestEnable = stencil_test;
  draw.state.depth_stencil.depthBoundsTestEnable = bounds_test;
  plan.draws.push_back(draw);
  return plan;
}

TEST(AttachmentMoves, StoredOnlyWithStoreOpStore) {
  const RenderPassPlan plan = plan_with_draw(false, false);
  for (VkAttachmentStoreOp op : {VK_ATTACHMENT_STORE_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_NONE}) {
    const PlannedAttachment a = attachment(VK_ATTACHMENT_LOAD_OP_LOAD, op);
    EXPECT_FALSE(mirror_aspect(plan, a, VK_IMAGE_ASPECT_COLOR_BIT, 0).stored);
    EXPECT_TRUE(mirror_aspect(plan, a, VK_IMAGE_ASPECT_COLOR_BIT, 0).loaded) << "LOAD always loads";
  }
  const PlannedAttachment kept = attachment(VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE);
  EXPECT_TRUE(mirror_aspect(plan, kept, VK_IMAGE_ASPECT_COLOR_BIT, 0).stored);
  EXPECT_TRUE(mirror_aspect(plan, kept, VK_IMAGE_ASPECT_COLOR_BIT, 0).loaded);
}

TEST(AttachmentMoves, DontCareInAndOutMovesNothingUnlessADrawReadsIt) {
  const PlannedAttachment a = attachment(VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                         VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE);
  const RenderPassPlan untested = plan_with_draw(false, false);
  for (VkImageAspectFlags aspect : {VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_ASPECT_STENCIL_BIT}) {
    const pom::expansion::MirroredAttachment m = mirror_aspect(untested, a, aspect, 0);
    EXPECT_FALSE(m.loaded) << aspect;
    EXPECT_FALSE(m.stored) << aspect;
  }
  // A draw's tests read the old values: they must be the image's, as natively.
  EXPECT_TRUE(mirror_aspect(plan_with_draw(true, false), a, VK_IMAGE_ASPECT_DEPTH_BIT, 0).loaded);
  EXPECT_TRUE(mirror_aspect(plan_with_draw(false, false, true), a, VK_IMAGE_ASPECT_DEPTH_BIT, 0).loaded);
  EXPECT_FALSE(mirror_aspect(plan_with_draw(true, false), a, VK_IMAGE_ASPECT_STENCIL_BIT, 0).loaded);
  EXPECT_TRUE(mirror_aspect(plan_with_draw(false, true), a, VK_IMAGE_ASPECT_STENCIL_BIT, 0).loaded);
  EXPECT_FALSE(mirror_aspect(plan_with_draw(false, true), a, VK_IMAGE_ASPECT_DEPTH_BIT, 0).loaded);
  // Colour is never read into anything kept but itself.
  EXPECT_FALSE(mirror_aspect(plan_with_draw(true, true), a, VK_IMAGE_ASPECT_COLOR_BIT, 0).loaded);
  // A draw without a depth/stencil state tests nothing.
  EXPECT_FALSE(mirror_aspect(plan_with_draw(true, true, true, false), a, VK_IMAGE_ASPECT_DEPTH_BIT, 0).loaded);
}

TEST(AttachmentMoves, DontCareInButStoredIsLoaded) {
  // The pixels no draw covers are stored: they must hold the image's own bits.
  const RenderPassPlan plan = plan_with_draw(false, false);
  const PlannedAttachment a = attachment(VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_STORE,
                                         VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_STORE);
  for (VkImageAspectFlags aspect : {VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_ASPECT_STENCIL_BIT})
    EXPECT_TRUE(mirror_aspect(plan, a, aspect, 0).loaded) << aspect;
}

TEST(AttachmentMoves, EachAspectHasItsOwnOps) {
  // sw_triangle's depth/stencil attachment: depth CLEAR / DONT_CARE, stencil DONT_CARE /
  // DONT_CARE, depth tested: depth filled from the clear, stencil untouched.
  RenderPassPlan plan = plan_with_draw(true, false);
  const PlannedAttachment ds = attachment(VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                          VK_ATTACHMENT_LOAD_OP_DONT_CARE, VK_ATTACHMENT_STORE_OP_DONT_CARE);
  EXPECT_TRUE(mirror_aspect(plan, ds, VK_IMAGE_ASPECT_DEPTH_BIT, 0).loaded);
  EXPECT_FALSE(mirror_aspect(plan, ds, VK_IMAGE_ASPECT_DEPTH_BIT, 0).stored);
  EXPECT_FALSE(mirror_aspect(plan, ds, VK_IMAGE_ASPECT_STENCIL_BIT, 0).loaded);
  EXPECT_TRUE(cleared_whole(plan, ds, VK_IMAGE_ASPECT_DEPTH_BIT));
  EXPECT_FALSE(cleared_whole(plan, ds, VK_IMAGE_ASPECT_STENCIL_BIT));
  const PlannedAttachment stencil_cleared = attachment(VK_ATTACHMENT_LOAD_OP_LOAD, VK_ATTACHMENT_STORE_OP_STORE,
                                                       VK_ATTACHMENT_LOAD_OP_CLEAR, VK_ATTACHMENT_STORE_OP_STORE);
  EXPECT_FALSE(cleared_whole(plan, stencil_cleared, VK_IMAGE_ASPECT_DEPTH_BIT));
  EXPECT_TRUE(cleared_whole(plan, stencil_cleared, VK_IMAGE_ASPECT_STENCIL_BIT));
  // Inside a smaller render area the pixels outside keep the image's bits: not a fill.
  plan.render_area.extent.width = 63;
  EXPECT_FALSE(cleared_whole(plan, ds, VK_IMAGE_ASPECT_DEPTH_BIT));
}

}  // namespace
}  // namespace pomtest
