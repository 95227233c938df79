// Applying state commands to GraphicsState (graphics_state.h).
#include "expansion/graphics_state.h"

#include <algorithm>
#include <cstring>

#include "tracking/object_tracker.h"

namespace pom {
namespace {

constexpr VkShaderStageFlags kGraphicsStages = VK_SHADER_STAGE_ALL_GRAPHICS | VK_SHADER_STAGE_TASK_BIT_EXT |
                                               VK_SHADER_STAGE_MESH_BIT_EXT;

template <typename T>
typename std::vector<T>::reference grow_to(std::vector<T>& v, size_t index) {
  if (v.size() <= index) v.resize(index + 1);
  return v[index];
}

void bind_pipeline(const ObjectTracker& objects, const CmdBindPipeline& c, GraphicsState& s) {
  s.pipeline_handle = c.pipeline;
  s.pipeline = objects.graphics_pipelines.find(c.pipeline);
  forget_static_states(s.pipeline.get(), s.dynamic);
}

// How many of pDynamicOffsets a set layout consumes: one per dynamic descriptor.
bool dynamic_descriptor_count(const DescriptorSetLayoutState* layout, uint32_t* count) {
  if (!layout) return false;
  *count = 0;
  for (const DescriptorSetLayoutState::Binding& b : layout->bindings) {
    if (b.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC || b.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC)
      *count += b.count;
  }
  return true;
}

void bind_descriptor_sets(const ObjectTracker& objects, const CmdBindDescriptorSets& c, GraphicsState& s) {
  auto layout = objects.pipeline_layouts.find(c.layout);
  uint32_t next_offset = 0;
  for (uint32_t i = 0; i < c.descriptorSetCount; ++i) {
    const uint32_t number = c.firstSet + i;
    BoundDescriptorSet& bound = grow_to(s.descriptor_sets, number);
    bound.set = c.pDescriptorSets[i];
    bound.layout = c.layout;
    bound.dynamic_offsets.clear();
    grow_to(s.pushed_descriptor_sets, number) = false;
    grow_to(s.push_descriptor_commands, number).clear();
    // Dynamic offsets are consumed set by set, in binding order of each set's layout.
    const DescriptorSetLayoutState* set_layout =
        layout && number < layout->set_layout_states.size() ? layout->set_layout_states[number].get() : nullptr;
    uint32_t count = 0;
    if (!dynamic_descriptor_count(set_layout, &count)) {
      if (c.dynamicOffsetCount > 0) s.unrepresentable = "dynamic offsets with a pipeline layout the layer did not see";
      continue;
    }
    for (uint32_t k = 0; k < count && next_offset < c.dynamicOffsetCount; ++k)
      bound.dynamic_offsets.push_back(c.pDynamicOffsets[next_offset++]);
  }
}

void push_constants(const CmdPushConstants& c, GraphicsState& s) {
  PushConstantState& p = s.push_constants;
  const size_t end = size_t(c.offset) + c.size;
  if (p.bytes.size() < end) {
    p.bytes.resize(end, 0);
    p.written.resize(end, 0);
  }
  std::memcpy(p.bytes.data() + c.offset, c.pValues, c.size);
  std::fill(p.written.begin() + c.offset, p.written.begin() + end, uint8_t(1));
  auto same = [&](const PushedRange& r) { return r.stages == c.stageFlags && r.offset == c.offset && r.size == c.size; };
  auto it = std::find_if(p.ranges.begin(), p.ranges.end(), same);
  if (it != p.ranges.end()) it->layout = c.layout;
  else p.ranges.push_back({c.layout, c.stageFlags, c.offset, c.size});
}

void bind_vertex_buffers(uint32_t first, uint32_t count, const VkBuffer* buffers, const VkDeviceSize* offsets,
                         const VkDeviceSize* sizes, GraphicsState& s) {
  for (uint32_t i = 0; i < count; ++i) {
    BoundVertexBuffer& b = grow_to(s.vertex_buffers, first + i);
    b.buffer = buffers[i];
    b.offset = offsets[i];
    b.size = sizes ? sizes[i] : VK_WHOLE_SIZE;
  }
}

void mark_pushed_descriptors(uint32_t set, GraphicsState& s) {
  grow_to(s.pushed_descriptor_sets, set) = true;
  grow_to(s.descriptor_sets, set) = BoundDescriptorSet{};
}

}  // namespace

StateCommandKind apply_state_command(const ObjectTracker& objects, const CommandHeader& cmd, GraphicsState& s) {
  if (is_dynamic_state_command(cmd.type)) {
    apply_dynamic_state_command(cmd, s.dynamic);
    return StateCommandKind::graphics;
  }
  switch (cmd.type) {
    case CmdType::CmdBindPipeline: {
      auto& c = static_cast<const CmdBindPipeline&>(cmd);
      if (c.pipelineBindPoint != VK_PIPELINE_BIND_POINT_GRAPHICS) return StateCommandKind::other_bind_point;
      bind_pipeline(objects, c, s);
      return StateCommandKind::graphics;
    }
    case CmdType::CmdBindVertexBuffers: {
      auto& c = static_cast<const CmdBindVertexBuffers&>(cmd);
      bind_vertex_buffers(c.firstBinding, c.bindingCount, c.pBuffers, c.pOffsets, nullptr, s);
      return StateCommandKind::graphics;
    }
    case CmdType::CmdBindVertexBuffers2: {
      auto& c = static_cast<const CmdBindVertexBuffers2&>(cmd);
      bind_vertex_buffers(c.firstBinding, c.bindingCount, c.pBuffers, c.pOffsets, c.pSizes, s);
      set_vertex_strides(c.firstBinding, c.bindingCount, c.pStrides, s.dynamic);
      return StateCommandKind::graphics;
    }
    case CmdType::CmdBindIndexBuffer: {
      auto& c = static_cast<const CmdBindIndexBuffer&>(cmd);
      s.index_buffer = {c.buffer, c.offset, c.indexType};
      return StateCommandKind::graphics;
    }
    case CmdType::CmdBindDescriptorSets: {
      auto& c = static_cast<const CmdBindDescriptorSets&>(cmd);
      if (c.pipelineBindPoint != VK_PIPELINE_BIND_POINT_GRAPHICS) return StateCommandKind::other_bind_point;
      bind_descriptor_sets(objects, c, s);
      return StateCommandKind::graphics;
    }
    case CmdType::CmdPushConstants: {
      auto& c = static_cast<const CmdPushConstants&>(cmd);
      if (!(c.stageFlags & kGraphicsStages)) return StateCommandKind::other_bind_point;
      push_constants(c, s);
      return StateCommandKind::graphics;
    }
    case CmdType::CmdPushDescriptorSetKHR: {
      auto& c = static_cast<const CmdPushDescriptorSetKHR&>(cmd);
      if (c.pipelineBindPoint != VK_PIPELINE_BIND_POINT_GRAPHICS) return StateCommandKind::other_bind_point;
      mark_pushed_descriptors(c.set, s);
      grow_to(s.push_descriptor_commands, c.set).push_back(&c);
      return StateCommandKind::graphics;
    }
    case CmdType::CmdPushDescriptorSetWithTemplateKHR: {
      auto& c = static_cast<const CmdPushDescriptorSetWithTemplateKHR&>(cmd);
      mark_pushed_descriptors(c.set, s);
      if (c.as_writes) {
        grow_to(s.push_descriptor_commands, c.set).push_back(c.as_writes);
      } else {
        // Another bind point, or descriptors without writes the machine can push: taken
        // as graphics, which can only make a pass fall back, never render wrongly.
        s.template_push_descriptors = true;
      }
      return StateCommandKind::graphics;
    }
    default: return StateCommandKind::not_state;
  }
}

}  // namespace pom
