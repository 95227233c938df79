// A translated shader stage as a compute pipeline that runs against the application's own
// descriptor sets and push constants: its pipeline layout is the app's set layouts
// (which carry the COMPUTE stage in pomegranate mode, compute_stage_layouts.cpp), the
// layer's own set at index `layer_set` = the app's set count, and one COMPUTE push range
// covering the app's push constants.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "commands.gen.h"
#include "vulkan/device_context.h"

namespace pom::expansion {

// What the app bound at the graphics bind point when the draw was recorded.
struct AppDescriptorSet {
  uint32_t set = 0;
  VkDescriptorSet handle = VK_NULL_HANDLE;
  std::vector<uint32_t> dynamic_offsets;
};

// Equal resources bind the same things: draws with equal resources (and the same
// pipeline and fragment state) can share one machine run.
struct AppResources;
bool operator==(const AppResources& a, const AppResources& b);

struct AppResources {
  std::vector<AppDescriptorSet> sets;
  // The app's vkCmdPushDescriptorSetKHR calls that define its push-descriptor sets, in
  // order (captured commands: they live as long as the command buffer's list).
  std::vector<const CmdPushDescriptorSetKHR*> push_descriptors;
  std::vector<uint8_t> push_constants;  // bytes [0, size) as the app pushed them
};

struct ComputeStage {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  uint32_t layer_set = 0;
  uint32_t push_bytes = 0;
};

// Creates the layout and the pipeline from the translated SPIR-V.
VkResult create_compute_stage(const gpu::DeviceContext& ctx, const std::vector<VkDescriptorSetLayout>& app_set_layouts,
                              uint32_t app_push_bytes, VkDescriptorSetLayout layer_set_layout,
                              const std::vector<uint32_t>& spirv, ComputeStage* out);
void destroy_compute_stage(const gpu::DeviceContext& ctx, ComputeStage* stage);

// Binds the stage's pipeline, the app's sets (those below layer_set) with their dynamic
// offsets, the app's push constants, and `layer_descriptor_set` at layer_set.
void record_bind_stage(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const ComputeStage& stage,
                       const AppResources& app, VkDescriptorSet layer_descriptor_set);
// The app's sets and push constants only (the caller binds the pipeline and layer set).
void record_bind_app_resources(const gpu::DeviceContext& ctx, VkCommandBuffer cmd, const ComputeStage& stage,
                               const AppResources& app);

}  // namespace pom::expansion
