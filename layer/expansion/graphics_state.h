// The graphics-bind-point state that a command buffer's state commands build up, applied
// as Vulkan defines it: bindings and dynamic state persist until replaced, binding a
// pipeline makes the dynamic values of the states it has static undefined
// (dynamic_state.h), and vkCmdExecuteCommands makes everything undefined. Used by the
// render-pass planner, which snapshots it at every draw.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "expansion/dynamic_state.h"
#include "expansion/render_pass_plan.h"

namespace pom {

struct ObjectTracker;

struct GraphicsState {
  VkPipeline pipeline_handle = VK_NULL_HANDLE;
  std::shared_ptr<const GraphicsPipelineState> pipeline;  // nullptr: none, or not tracked
  std::vector<BoundDescriptorSet> descriptor_sets;         // index = set number
  std::vector<bool> pushed_descriptor_sets;                // set numbers last given push descriptors
  // Per set number: the pushes since that set was last bound (a later push may write only
  // some bindings, so all of them are kept).
  std::vector<std::vector<const CmdPushDescriptorSetKHR*>> push_descriptor_commands;
  bool template_push_descriptors = false;  // a set holds descriptors pushed with a template
  PushConstantState push_constants;
  std::vector<BoundVertexBuffer> vertex_buffers;  // index = binding
  BoundIndexBuffer index_buffer;
  DynamicState dynamic;
  // Set when a state command could not be represented (its draws must not be planned).
  std::string unrepresentable;
};

enum class StateCommandKind {
  graphics,        // a state command of the graphics bind point, applied
  other_bind_point,  // a state command of another bind point: no graphics effect
  not_state,       // not a state command
};

// Applies `cmd` to `state` when it is a state command.
StateCommandKind apply_state_command(const ObjectTracker& objects, const CommandHeader& cmd, GraphicsState& state);

}  // namespace pom
