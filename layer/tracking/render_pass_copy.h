// Copies of vkCreateRenderPass and vkCreateRenderPass2 create infos into one form,
// RenderPassState (tracked_objects.h).
#pragma once

#include <vulkan/vulkan.h>

#include <memory>

#include "tracking/tracked_objects.h"

namespace pom {

std::shared_ptr<const RenderPassState> copy_render_pass(const VkRenderPassCreateInfo& info);
std::shared_ptr<const RenderPassState> copy_render_pass2(const VkRenderPassCreateInfo2& info);

}  // namespace pom
