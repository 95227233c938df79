// Replays captured command lists into a real command buffer of the layer. Secondary
// command buffers are inlined at vkCmdExecuteCommands, so render passes that were begun
// with secondary contents are replayed with inline contents.
#pragma once

#include <vulkan/vulkan.h>

#include "commands.gen.h"

namespace pom {

struct DeviceState;
class CommandRecorder;

class ReplayContext {
 public:
  ReplayContext(DeviceState& device, VkCommandBuffer target) : device_(device), target_(target) {}

  VkCommandBuffer target() const { return target_; }
  const CommandDispatch& dispatch() const;
  DeviceState& device() { return device_; }

  // Replays every command of `list`; nested secondaries recurse through here.
  void replay_list(const CommandRecorder& list);

  // The first problem met (a secondary that is not executable, nesting too deep).
  VkResult result() const { return result_; }
  void fail(VkResult r) {
    if (result_ == VK_SUCCESS) result_ = r;
  }
  int depth() const { return depth_; }

 private:
  DeviceState& device_;
  VkCommandBuffer target_;
  VkResult result_ = VK_SUCCESS;
  int depth_ = 0;
};

}  // namespace pom
