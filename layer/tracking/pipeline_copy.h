// Deep copies of shader module and graphics pipeline create infos into tracked states.
// A pipeline the copy cannot describe fully (libraries, unknown shader modules, unusual
// flags) comes back with unsupported_reason set, never as an error: the application's
// call always goes on to the driver unchanged.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>

#include "tracking/object_tracker.h"

namespace pom {

std::shared_ptr<const ShaderModuleState> copy_shader_module(const VkShaderModuleCreateInfo& info);

// The application's set layout, before the layer adds the COMPUTE stage.
std::shared_ptr<const DescriptorSetLayoutState> copy_descriptor_set_layout(const VkDescriptorSetLayoutCreateInfo& info);

// The application's pipeline layout (its own push-constant ranges), with snapshots of
// the set layouts it names.
std::shared_ptr<const PipelineLayoutState> copy_pipeline_layout(const ObjectTracker& objects,
                                                                const VkPipelineLayoutCreateInfo& info);

// Looks up the shader modules, pipeline layout and render pass `info` names in `objects`.
std::shared_ptr<const GraphicsPipelineState> copy_graphics_pipeline(const ObjectTracker& objects,
                                                                    const VkGraphicsPipelineCreateInfo& info);

}  // namespace pom
