// The Pomegranate pipeline runs the application's shaders as compute shaders with the
// application's own descriptor sets and push constants (DESIGN.md section 4), so every
// descriptor binding and push-constant range a graphics stage uses must also be visible
// to the COMPUTE stage. In pomegranate mode the layer adds the COMPUTE stage to every
// descriptor binding a graphics stage uses, and gives each pipeline layout with graphics
// push constants one COMPUTE range spanning them all (a stage may appear in only one
// range); vkCmdPushConstants on such a layout must then name COMPUTE too, since the
// COMPUTE range overlaps every byte it updates. A layout that already has a COMPUTE
// range is left as it is.
#pragma once

#include <vulkan/vulkan.h>

namespace pom {

// `stages` plus COMPUTE when it names a graphics stage the pipeline translates.
VkShaderStageFlags with_compute_stage(VkShaderStageFlags stages);

}  // namespace pom
