// Hand-written capture and replay of the commands listed in special_commands.h and in the
// generator's CUSTOM_* sets.
#include "capture/special_commands.h"

#include <algorithm>
#include <shared_mutex>

#include "capture/command_recorder.h"
#include "capture/replay.h"
#include "common/log.h"
#include "layer_state.h"

namespace pom {

// Only the pointer that matches descriptorType is valid; the others may be garbage.
void deep_copy(CommandArena& a, VkWriteDescriptorSet& s) {
  s.pNext = copy_pnext_chain(a, s.pNext);
  const VkDescriptorImageInfo* images = nullptr;
  const VkDescriptorBufferInfo* buffers = nullptr;
  const VkBufferView* texel_buffers = nullptr;
  switch (s.descriptorType) {
    case VK_DESCRIPTOR_TYPE_SAMPLER:
    case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER:
    case VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE:
    case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
    case VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT:
      images = a.copy_array(s.pImageInfo, s.descriptorCount);
      break;
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER:
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER:
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC:
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC:
      buffers = a.copy_array(s.pBufferInfo, s.descriptorCount);
      break;
    case VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER:
    case VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER:
      texel_buffers = a.copy_array(s.pTexelBufferView, s.descriptorCount);
      break;
    default:
      // Inline uniform blocks and acceleration structures carry their data in pNext.
      break;
  }
  s.pImageInfo = images;
  s.pBufferInfo = buffers;
  s.pTexelBufferView = texel_buffers;
}

namespace {

size_t template_entry_element_size(VkDescriptorType type) {
  switch (type) {
    case VK_DESCRIPTOR_TYPE_SAMPLER:
    case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER:
    case VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE:
    case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
    case VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT:
      return sizeof(VkDescriptorImageInfo);
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER:
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER:
    case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC:
    case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC:
      return sizeof(VkDescriptorBufferInfo);
    case VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER:
    case VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER:
      return sizeof(VkBufferView);
    case VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR:
      return sizeof(VkAccelerationStructureKHR);
    default:
      return 0;
  }
}

// Bytes of pData that a template reads: the end of its furthest element.
size_t template_data_size(const DescriptorTemplateState& t) {
  size_t size = 0;
  for (const VkDescriptorUpdateTemplateEntry& e : t.entries) {
    if (e.descriptorCount == 0) continue;
    size_t end;
    if (e.descriptorType == VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK) {
      end = e.offset + e.descriptorCount;  // descriptorCount is a byte count here
    } else {
      end = e.offset + size_t(e.descriptorCount - 1) * e.stride + template_entry_element_size(e.descriptorType);
    }
    size = std::max(size, end);
  }
  return size;
}

// A push-descriptor template's data as the descriptor writes it stands for (one per
// entry, elements packed), in the recorder's arena; nullptr when the template is not for
// the graphics bind point or an entry's type has no plain element array.
const CmdPushDescriptorSetKHR* template_push_as_writes(CommandRecorder& rec, const DescriptorTemplateState& t,
                                                       VkPipelineLayout layout, uint32_t set, const void* data) {
  if (t.type != VK_DESCRIPTOR_UPDATE_TEMPLATE_TYPE_PUSH_DESCRIPTORS_KHR ||
      t.bind_point != VK_PIPELINE_BIND_POINT_GRAPHICS)
    return nullptr;
  CommandArena& a = rec.arena();
  auto* writes = static_cast<VkWriteDescriptorSet*>(
      a.allocate(sizeof(VkWriteDescriptorSet) * std::max<size_t>(t.entries.size(), 1), alignof(VkWriteDescriptorSet)));
  if (!writes) return nullptr;
  uint32_t count = 0;
  const auto* bytes = static_cast<const uint8_t*>(data);
  for (const VkDescriptorUpdateTemplateEntry& e : t.entries) {
    if (e.descriptorCount == 0) continue;
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstBinding = e.dstBinding;
    w.dstArrayElement = e.dstArrayElement;
    w.descriptorCount = e.descriptorCount;
    w.descriptorType = e.descriptorType;
    const uint8_t* at = bytes + e.offset;
    switch (e.descriptorType) {
      case VK_DESCRIPTOR_TYPE_SAMPLER:
      case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER:
      case VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE:
      case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
      case VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT:
        w.pImageInfo = a.copy_strided(reinterpret_cast<const VkDescriptorImageInfo*>(at), e.descriptorCount, e.stride);
        break;
      case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER:
      case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER:
      case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC:
      case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC:
        w.pBufferInfo = a.copy_strided(reinterpret_cast<const VkDescriptorBufferInfo*>(at), e.descriptorCount, e.stride);
        break;
      case VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER:
      case VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER:
        w.pTexelBufferView = a.copy_strided(reinterpret_cast<const VkBufferView*>(at), e.descriptorCount, e.stride);
        break;
      case VK_DESCRIPTOR_TYPE_INLINE_UNIFORM_BLOCK: {
        auto* block = a.allocate_object<VkWriteDescriptorSetInlineUniformBlock>();
        if (!block) return nullptr;
        block->sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET_INLINE_UNIFORM_BLOCK;
        block->dataSize = e.descriptorCount;  // a byte count for inline uniform blocks
        block->pData = a.copy_bytes(at, e.descriptorCount);
        w.pNext = block;
        break;
      }
      default: return nullptr;  // acceleration structures
    }
    writes[count++] = w;
  }
  CmdPushDescriptorSetKHR* push = rec.allocate<CmdPushDescriptorSetKHR>();
  if (!push) return nullptr;
  push->pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  push->layout = layout;
  push->set = set;
  push->descriptorWriteCount = count;
  push->pDescriptorWrites = writes;
  return push;
}

VkSubpassContents inline_contents(VkSubpassContents contents) {
  // Secondaries are inlined by replay_CmdExecuteCommands.
  return contents == VK_SUBPASS_CONTENTS_SECONDARY_COMMAND_BUFFERS ? VK_SUBPASS_CONTENTS_INLINE : contents;
}

}  // namespace

VKAPI_ATTR void VKAPI_CALL capture_CmdPushDescriptorSetWithTemplateKHR(
    VkCommandBuffer commandBuffer, VkDescriptorUpdateTemplate descriptorUpdateTemplate,
    VkPipelineLayout layout, uint32_t set, const void* pData) {
  CommandRecorder* rec = recorder_for(commandBuffer, "vkCmdPushDescriptorSetWithTemplateKHR");
  if (!rec) return;
  DeviceState* device = find_device(dispatch_key(commandBuffer));
  size_t size = 0;
  bool known = false;
  const CmdPushDescriptorSetKHR* as_writes = nullptr;
  if (device) {
    // Decoded under the lock from the tracked entry itself, not from a copy of its entries.
    std::shared_lock<std::shared_mutex> lock(device->template_mutex);
    auto it = device->templates.find(descriptorUpdateTemplate);
    if (it != device->templates.end()) {
      known = true;
      size = template_data_size(it->second);
      as_writes = template_push_as_writes(*rec, it->second, layout, set, pData);
    }
  }
  if (!known) {
    POM_LOG_ERROR("vkCmdPushDescriptorSetWithTemplateKHR: unknown descriptor update template; "
                  "the command buffer is marked invalid");
    rec->fail(VK_ERROR_UNKNOWN);
    return;
  }
  CmdPushDescriptorSetWithTemplateKHR* c = rec->allocate<CmdPushDescriptorSetWithTemplateKHR>();
  if (!c) return;
  c->descriptorUpdateTemplate = descriptorUpdateTemplate;
  c->layout = layout;
  c->set = set;
  c->pData = rec->arena().copy_bytes(pData, size);
  c->as_writes = as_writes;
  rec->commit(c);
}

void replay_CmdExecuteCommands(const CmdExecuteCommands& cmd, ReplayContext& ctx) {
  for (uint32_t i = 0; i < cmd.commandBufferCount; ++i) {
    CommandBufferState* secondary = find_command_buffer(cmd.pCommandBuffers[i]);
    if (!secondary || secondary->state != RecordingState::executable) {
      POM_LOG_ERROR("vkCmdExecuteCommands: secondary command buffer %p is not executable at submit",
                    static_cast<void*>(cmd.pCommandBuffers[i]));
      ctx.fail(VK_ERROR_UNKNOWN);
      continue;
    }
    ctx.replay_list(secondary->recorder);
  }
}

void replay_CmdBeginRenderPass(const CmdBeginRenderPass& cmd, ReplayContext& ctx) {
  ctx.dispatch().CmdBeginRenderPass(ctx.target(), cmd.pRenderPassBegin, inline_contents(cmd.contents));
}

void replay_CmdNextSubpass(const CmdNextSubpass& cmd, ReplayContext& ctx) {
  ctx.dispatch().CmdNextSubpass(ctx.target(), inline_contents(cmd.contents));
}

void replay_CmdBeginRenderPass2(const CmdBeginRenderPass2& cmd, ReplayContext& ctx) {
  VkSubpassBeginInfo begin = *cmd.pSubpassBeginInfo;
  begin.contents = inline_contents(begin.contents);
  ctx.dispatch().CmdBeginRenderPass2(ctx.target(), cmd.pRenderPassBegin, &begin);
}

void replay_CmdNextSubpass2(const CmdNextSubpass2& cmd, ReplayContext& ctx) {
  VkSubpassBeginInfo begin = *cmd.pSubpassBeginInfo;
  begin.contents = inline_contents(begin.contents);
  ctx.dispatch().CmdNextSubpass2(ctx.target(), &begin, cmd.pSubpassEndInfo);
}

void replay_CmdBeginRendering(const CmdBeginRendering& cmd, ReplayContext& ctx) {
  VkRenderingInfo info = *cmd.pRenderingInfo;
  info.flags &= ~VkRenderingFlags(VK_RENDERING_CONTENTS_SECONDARY_COMMAND_BUFFERS_BIT);
  ctx.dispatch().CmdBeginRendering(ctx.target(), &info);
}

}  // namespace pom
