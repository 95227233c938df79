// The one list of the layer's own (non-vkCmd) entry points. Each X-macro entry generates
// a member of the dispatch table (the next layer's function), its initialisation, and the
// vkGetInstanceProcAddr / vkGetDeviceProcAddr lookup of the layer's implementation.
// vkCmd* entry points come from the generated list in commands.gen.h.
//
// X(Name, Intercept): Name without "vk"; Intercept is ALWAYS (every mode), CAPTURE (only
// when the layer captures command buffers, i.e. not in passthrough mode) or POMEGRANATE
// (only when render passes go through the Pomegranate pipeline).
//
// POM_DEVICE_LAYER_ENTRY_POINTS are the layer's own extension, VK_POMEGRANATE_parallel_api
// (include/vulkan/vk_pomegranate_parallel_api.h): no layer below has them, so they have no
// dispatch member, and vkGetDeviceProcAddr returns them only for a device that enabled
// the extension (intercept kind PARALLEL_API, which implies capturing).
#pragma once

#define POM_INSTANCE_ENTRY_POINTS(X)           \
  X(CreateInstance, ALWAYS)                    \
  X(DestroyInstance, ALWAYS)                   \
  X(GetInstanceProcAddr, ALWAYS)               \
  X(CreateDevice, ALWAYS)                      \
  X(EnumerateDeviceExtensionProperties, CAPTURE)

#define POM_DEVICE_ENTRY_POINTS(X)       \
  X(GetDeviceProcAddr, ALWAYS)           \
  X(DestroyDevice, ALWAYS)               \
  X(GetDeviceQueue, CAPTURE)             \
  X(GetDeviceQueue2, CAPTURE)            \
  X(DestroyCommandPool, CAPTURE)         \
  X(ResetCommandPool, CAPTURE)           \
  X(TrimCommandPool, CAPTURE)            \
  X(AllocateCommandBuffers, CAPTURE)     \
  X(FreeCommandBuffers, CAPTURE)         \
  X(BeginCommandBuffer, CAPTURE)         \
  X(EndCommandBuffer, CAPTURE)           \
  X(ResetCommandBuffer, CAPTURE)         \
  X(QueueSubmit, CAPTURE)                \
  X(QueueSubmit2, CAPTURE)               \
  X(QueueWaitIdle, CAPTURE)              \
  X(DeviceWaitIdle, CAPTURE)             \
  X(CreateDescriptorUpdateTemplate, CAPTURE) \
  X(DestroyDescriptorUpdateTemplate, CAPTURE) \
  X(CreateDescriptorSetLayout, POMEGRANATE)  \
  X(DestroyDescriptorSetLayout, POMEGRANATE) \
  X(CreatePipelineLayout, POMEGRANATE)       \
  X(DestroyPipelineLayout, POMEGRANATE)      \
  X(CreateShaderModule, POMEGRANATE)         \
  X(DestroyShaderModule, POMEGRANATE)        \
  X(CreateGraphicsPipelines, POMEGRANATE)    \
  X(DestroyPipeline, POMEGRANATE)            \
  X(CreateRenderPass, POMEGRANATE)           \
  X(CreateRenderPass2, POMEGRANATE)          \
  X(DestroyRenderPass, POMEGRANATE)          \
  X(CreateFramebuffer, POMEGRANATE)          \
  X(DestroyFramebuffer, POMEGRANATE)         \
  X(CreateImage, POMEGRANATE)                \
  X(DestroyImage, POMEGRANATE)               \
  X(CreateImageView, POMEGRANATE)            \
  X(DestroyImageView, POMEGRANATE)           \
  X(CreateQueryPool, POMEGRANATE)            \
  X(DestroyQueryPool, POMEGRANATE)           \
  X(CreateSampler, POMEGRANATE)              \
  X(DestroySampler, POMEGRANATE)             \
  X(CreateBuffer, POMEGRANATE)               \
  X(DestroyBuffer, POMEGRANATE)              \
  X(GetDeviceBufferMemoryRequirements, POMEGRANATE) \
  X(GetDeviceImageMemoryRequirements, POMEGRANATE)  \
  X(CreateSwapchainKHR, POMEGRANATE)         \
  X(DestroySwapchainKHR, POMEGRANATE)        \
  X(GetSwapchainImagesKHR, POMEGRANATE)      \
  X(QueuePresentKHR, POMEGRANATE)

#define POM_DEVICE_LAYER_ENTRY_POINTS(X) \
  X(CreateGraphicsBarrierPOM)            \
  X(DestroyGraphicsBarrierPOM)           \
  X(CreateGraphicsSemaphorePOM)          \
  X(DestroyGraphicsSemaphorePOM)         \
  X(CmdGraphicsBarrierPOM)               \
  X(CmdGraphicsSemaphorePPOM)            \
  X(CmdGraphicsSemaphoreVPOM)

// Extension names of the entry points above: X(Name, "vkAliasName"). An alias is
// intercepted in the modes its entry point is.
#define POM_DEVICE_ENTRY_POINT_ALIASES(X)                              \
  X(TrimCommandPool, "vkTrimCommandPoolKHR")                           \
  X(QueueSubmit2, "vkQueueSubmit2KHR")                                 \
  X(CreateDescriptorUpdateTemplate, "vkCreateDescriptorUpdateTemplateKHR") \
  X(DestroyDescriptorUpdateTemplate, "vkDestroyDescriptorUpdateTemplateKHR") \
  X(CreateRenderPass2, "vkCreateRenderPass2KHR")                      \
  X(GetDeviceBufferMemoryRequirements, "vkGetDeviceBufferMemoryRequirementsKHR") \
  X(GetDeviceImageMemoryRequirements, "vkGetDeviceImageMemoryRequirementsKHR")

// Device functions the layer calls but does not intercept.
#define POM_DEVICE_CALLED_FUNCTIONS(X) \
  X(CreateCommandPool)                 \
  X(CreateFence)                       \
  X(DestroyFence)                      \
  X(ResetFences)                       \
  X(GetFenceStatus)                    \
  X(WaitForFences)

// Instance functions the layer calls but does not intercept.
#define POM_INSTANCE_CALLED_FUNCTIONS(X)  \
  X(GetPhysicalDeviceProperties)          \
  X(GetPhysicalDeviceProperties2)         \
  X(GetPhysicalDeviceFeatures)            \
  X(GetPhysicalDeviceMemoryProperties)    \
  X(GetPhysicalDeviceQueueFamilyProperties) \
  X(GetPhysicalDeviceImageFormatProperties) \
  X(GetPhysicalDeviceSurfaceCapabilitiesKHR)
