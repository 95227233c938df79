// The Vulkan device functions the runtime's GPU stages call, as one table loaded through a
// vkGetDeviceProcAddr: the layer passes the next layer's (so our own work goes straight
// to the driver), tests pass the loader's. One X-macro list generates the members and
// the loader.
#pragma once

#include <vulkan/vulkan.h>

namespace pom::gpu {

#define POM_GPU_DEVICE_FUNCTIONS(X) \
  X(CreateBuffer)                   \
  X(DestroyBuffer)                  \
  X(GetBufferMemoryRequirements)    \
  X(AllocateMemory)                 \
  X(FreeMemory)                     \
  X(BindBufferMemory)               \
  X(MapMemory)                      \
  X(UnmapMemory)                    \
  X(CreateShaderModule)             \
  X(DestroyShaderModule)            \
  X(CreateDescriptorSetLayout)      \
  X(DestroyDescriptorSetLayout)     \
  X(CreatePipelineLayout)           \
  X(DestroyPipelineLayout)          \
  X(CreateComputePipelines)         \
  X(DestroyPipeline)                \
  X(CreateDescriptorPool)           \
  X(DestroyDescriptorPool)          \
  X(ResetDescriptorPool)            \
  X(AllocateDescriptorSets)         \
  X(UpdateDescriptorSets)           \
  X(CreateCommandPool)              \
  X(DestroyCommandPool)             \
  X(AllocateCommandBuffers)         \
  X(FreeCommandBuffers)             \
  X(ResetCommandBuffer)             \
  X(BeginCommandBuffer)             \
  X(EndCommandBuffer)               \
  X(CmdBindPipeline)                \
  X(CmdBindDescriptorSets)          \
  X(CmdPushConstants)               \
  X(CmdDispatch)                    \
  X(CmdDispatchIndirect)            \
  X(CmdPipelineBarrier)             \
  X(CmdFillBuffer)                  \
  X(CmdCopyBuffer)                  \
  X(CmdCopyImageToBuffer)           \
  X(CmdCopyBufferToImage)           \
  X(CreateFence)                    \
  X(DestroyFence)                   \
  X(WaitForFences)                  \
  X(ResetFences)                    \
  X(CreateQueryPool)                \
  X(DestroyQueryPool)               \
  X(CmdResetQueryPool)              \
  X(CmdWriteTimestamp)              \
  X(GetQueryPoolResults)            \
  X(QueueSubmit)

struct DeviceFunctions {
#define POM_GPU_MEMBER(name) PFN_vk##name name = nullptr;
  POM_GPU_DEVICE_FUNCTIONS(POM_GPU_MEMBER)
#undef POM_GPU_MEMBER
  // Optional (null unless the application enabled VK_KHR_push_descriptor, which it then
  // uses): the layer pushes the app's push descriptors again at the compute bind point.
  PFN_vkCmdPushDescriptorSetKHR CmdPushDescriptorSetKHR = nullptr;

  // Loads every member; false (and the missing name in *missing) if one is absent.
  bool load(PFN_vkGetDeviceProcAddr get, VkDevice device, const char** missing);
};

}  // namespace pom::gpu
