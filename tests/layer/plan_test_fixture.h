// The fixture of the render-pass plan and object-tracking tests: the in-process layer in
// pomegranate mode with validation below it, the test objects, and access to what the
// layer captured (command lists) and tracked (object maps). Every test ends with no
// validation error unless it provokes one on purpose.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "entry_points.h"
#include "expansion/render_pass_plan.h"
#include "in_process_layer.h"
#include "layer_state.h"
#include "plan_test_objects.h"

namespace pomtest {

class PlanFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(pom::pomegranate_mode()) << "these tests run with POMEGRANATE_MODE=pomegranate";
    layer_ = std::make_unique<InProcessLayer>();
    objects_ = std::make_unique<TestObjects>(*layer_);
  }
  void TearDown() override {
    objects_.reset();
    if (layer_) layer_->shutdown();  // validation reports leaks at vkDestroyDevice
    if (layer_ && expect_clean_validation_) {
      EXPECT_EQ(layer_->validation_errors(), 0u) << layer_->validation_messages();
    }
  }

  const VulkanFunctions& vk() const { return layer_->vk(); }
  VkDevice device() const { return layer_->device(); }
  pom::DeviceState& device_state() const { return *pom::find_device(pom::dispatch_key(layer_->device())); }
  const pom::ObjectTracker& tracked() const { return device_state().objects; }

  void begin(VkCommandBuffer cb) {
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    POMTEST_VK(vk().BeginCommandBuffer(cb, &info));
  }

  // The captured list of `cb` (recorded through the layer).
  const pom::CommandRecorder& captured(VkCommandBuffer cb) const { return pom::find_command_buffer(cb)->recorder; }

  // Plans the `nth` render pass (0 = first) begun in `cb`.
  pom::RenderPassPlanResult plan(VkCommandBuffer cb, int nth = 0) const {
    const pom::CommandRecorder& list = captured(cb);
    for (const pom::CommandHeader* c = list.first(); c; c = c->next) {
      const bool is_begin = c->type == pom::CmdType::CmdBeginRenderPass || c->type == pom::CmdType::CmdBeginRenderPass2 ||
                            c->type == pom::CmdType::CmdBeginRendering;
      if (is_begin && nth-- == 0) return pom::plan_render_pass(tracked(), list, c);
    }
    pom::RenderPassPlanResult none;
    none.unsupported_reason = "(test) no such render pass";
    return none;
  }

  std::unique_ptr<InProcessLayer> layer_;
  std::unique_ptr<TestObjects> objects_;
  bool expect_clean_validation_ = true;
};

}  // namespace pomtest
