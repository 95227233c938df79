// The command classifications of command_kinds.h.
#include "capture/command_kinds.h"

#include <cstring>

namespace pom {

bool is_render_pass_begin(CmdType type) {
  return type == CmdType::CmdBeginRenderPass || type == CmdType::CmdBeginRenderPass2 ||
         type == CmdType::CmdBeginRendering;
}

bool ends_render_pass_begun_by(CmdType begin, CmdType type) {
  if (begin == CmdType::CmdBeginRendering) return type == CmdType::CmdEndRendering;
  return type == CmdType::CmdEndRenderPass || type == CmdType::CmdEndRenderPass2;
}

bool is_draw_command(CmdType type) { return std::strncmp(cmd_type_name(type), "vkCmdDraw", 9) == 0; }

bool is_state_command(CmdType type) {
  switch (type) {
    case CmdType::CmdBindPipeline:
    case CmdType::CmdBindDescriptorSets:
    case CmdType::CmdBindVertexBuffers:
    case CmdType::CmdBindVertexBuffers2:
    case CmdType::CmdBindIndexBuffer:
    case CmdType::CmdPushConstants:
    case CmdType::CmdPushDescriptorSetKHR:
    case CmdType::CmdPushDescriptorSetWithTemplateKHR:
      return true;
    default: break;
  }
  const char* name = cmd_type_name(type);
  // vkCmdSet* is dynamic state, except the event commands, which are synchronisation.
  return std::strncmp(name, "vkCmdSet", 8) == 0 && std::strncmp(name, "vkCmdSetEvent", 13) != 0;
}

}  // namespace pom
