// The hand-written parts of command capture and replay that the generator leaves out
// (see layer/codegen/gen_commands.py): commands whose parameters depend on state the
// registry cannot describe, and commands whose replay is not a plain re-issue.
#pragma once

#include <vulkan/vulkan.h>

namespace pom {

// Copies the template-defined data of a push descriptor update (the layout of pData is
// only known from the descriptor update template).
VKAPI_ATTR void VKAPI_CALL capture_CmdPushDescriptorSetWithTemplateKHR(
    VkCommandBuffer commandBuffer, VkDescriptorUpdateTemplate descriptorUpdateTemplate,
    VkPipelineLayout layout, uint32_t set, const void* pData);

}  // namespace pom
