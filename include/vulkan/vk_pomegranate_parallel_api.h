/*
 * vk_pomegranate_parallel_api.h: VK_POMEGRANATE_parallel_api, the parallel API of
 * Pomegranate (Eldridge, Igehy, Hanrahan, SIGGRAPH 2000, section 2.2) as a Vulkan device
 * extension. It is implemented entirely by the layer VK_LAYER_POMEGRANATE_sort_everywhere;
 * no driver knows it. Include it after <vulkan/vulkan.h>.
 *
 * Several command buffers submitted in one batch with VkParallelContextsSubmitInfoPOM
 * are graphics contexts that the layer interleaves, instead of executing one after
 * another; their order is constrained only by graphics barriers (glBarrierExec) and
 * graphics semaphores (glSemaphoreP / glSemaphoreV) recorded into them. See
 * docs/parallel-api.md for the semantics, the submit rules and the error codes.
 *
 * Enum values: Khronos numbers extension enumerants 1000000000 + (N - 1) * 1000 + offset
 * for registered extension number N. This extension is not registered, so it takes the
 * block of N = 1000 (1000999000 - 1000999999): the highest number registered in the
 * Vulkan 1.3.239 registry is 511, and a value in this block can only collide once
 * Khronos registers a thousandth extension. Nothing below the layer ever sees these
 * values: the layer removes its structures from every chain it passes down.
 */
#ifndef VK_POMEGRANATE_PARALLEL_API_H_
#define VK_POMEGRANATE_PARALLEL_API_H_ 1

#include <vulkan/vulkan.h>

#ifdef __cplusplus
extern "C" {
#endif

#define VK_POMEGRANATE_parallel_api 1
#define VK_POMEGRANATE_PARALLEL_API_SPEC_VERSION 1
#define VK_POMEGRANATE_PARALLEL_API_EXTENSION_NAME "VK_POMEGRANATE_parallel_api"

/* A graphics barrier: `count` contexts meet at every vkCmdGraphicsBarrierPOM on it. */
VK_DEFINE_NON_DISPATCHABLE_HANDLE(VkGraphicsBarrierPOM)
/* A graphics semaphore: a counter, raised by V, lowered by P (which waits while it is 0). */
VK_DEFINE_NON_DISPATCHABLE_HANDLE(VkGraphicsSemaphorePOM)

#define VK_STRUCTURE_TYPE_GRAPHICS_BARRIER_CREATE_INFO_POM ((VkStructureType)1000999000)
#define VK_STRUCTURE_TYPE_GRAPHICS_SEMAPHORE_CREATE_INFO_POM ((VkStructureType)1000999001)
#define VK_STRUCTURE_TYPE_PARALLEL_CONTEXTS_SUBMIT_INFO_POM ((VkStructureType)1000999002)

/* glBarrierCreate(name, count). */
typedef struct VkGraphicsBarrierCreateInfoPOM {
  VkStructureType sType; /* VK_STRUCTURE_TYPE_GRAPHICS_BARRIER_CREATE_INFO_POM */
  const void* pNext;     /* NULL */
  uint32_t count;        /* contexts participating in the barrier, at least 1 */
  const char* pName;     /* optional (may be NULL): named in the layer's log lines */
} VkGraphicsBarrierCreateInfoPOM;

/* glSemaphoreCreate(name, initialCount). */
typedef struct VkGraphicsSemaphoreCreateInfoPOM {
  VkStructureType sType; /* VK_STRUCTURE_TYPE_GRAPHICS_SEMAPHORE_CREATE_INFO_POM */
  const void* pNext;     /* NULL */
  uint32_t initialCount; /* P operations that pass before any V */
  const char* pName;     /* optional (may be NULL): named in the layer's log lines */
} VkGraphicsSemaphoreCreateInfoPOM;

/*
 * Extends VkSubmitInfo and VkSubmitInfo2. The command buffers of the batch it extends
 * are parallel graphics contexts, context i being the i-th command buffer: the layer
 * resolves their barriers and semaphores and executes their work in an interleaving
 * that satisfies every one of them, instead of executing the command buffers one after
 * another. Graphics semaphores start every such batch at their initial count.
 */
typedef struct VkParallelContextsSubmitInfoPOM {
  VkStructureType sType; /* VK_STRUCTURE_TYPE_PARALLEL_CONTEXTS_SUBMIT_INFO_POM */
  const void* pNext;
} VkParallelContextsSubmitInfoPOM;

typedef VkResult(VKAPI_PTR* PFN_vkCreateGraphicsBarrierPOM)(VkDevice device,
                                                            const VkGraphicsBarrierCreateInfoPOM* pCreateInfo,
                                                            const VkAllocationCallbacks* pAllocator,
                                                            VkGraphicsBarrierPOM* pBarrier);
typedef void(VKAPI_PTR* PFN_vkDestroyGraphicsBarrierPOM)(VkDevice device, VkGraphicsBarrierPOM barrier,
                                                         const VkAllocationCallbacks* pAllocator);
typedef VkResult(VKAPI_PTR* PFN_vkCreateGraphicsSemaphorePOM)(VkDevice device,
                                                              const VkGraphicsSemaphoreCreateInfoPOM* pCreateInfo,
                                                              const VkAllocationCallbacks* pAllocator,
                                                              VkGraphicsSemaphorePOM* pSemaphore);
typedef void(VKAPI_PTR* PFN_vkDestroyGraphicsSemaphorePOM)(VkDevice device, VkGraphicsSemaphorePOM semaphore,
                                                           const VkAllocationCallbacks* pAllocator);
/* glBarrierExec(barrier). */
typedef void(VKAPI_PTR* PFN_vkCmdGraphicsBarrierPOM)(VkCommandBuffer commandBuffer, VkGraphicsBarrierPOM barrier);
/* glSemaphoreP(semaphore). */
typedef void(VKAPI_PTR* PFN_vkCmdGraphicsSemaphorePPOM)(VkCommandBuffer commandBuffer,
                                                        VkGraphicsSemaphorePOM semaphore);
/* glSemaphoreV(semaphore). */
typedef void(VKAPI_PTR* PFN_vkCmdGraphicsSemaphoreVPOM)(VkCommandBuffer commandBuffer,
                                                        VkGraphicsSemaphorePOM semaphore);

#ifndef VK_NO_PROTOTYPES
/* No library exports these: get them with vkGetDeviceProcAddr once the extension is
   enabled on the device. The prototypes are for code that defines its own trampolines. */
VKAPI_ATTR VkResult VKAPI_CALL vkCreateGraphicsBarrierPOM(VkDevice device,
                                                          const VkGraphicsBarrierCreateInfoPOM* pCreateInfo,
                                                          const VkAllocationCallbacks* pAllocator,
                                                          VkGraphicsBarrierPOM* pBarrier);
VKAPI_ATTR void VKAPI_CALL vkDestroyGraphicsBarrierPOM(VkDevice device, VkGraphicsBarrierPOM barrier,
                                                       const VkAllocationCallbacks* pAllocator);
VKAPI_ATTR VkResult VKAPI_CALL vkCreateGraphicsSemaphorePOM(VkDevice device,
                                                            const VkGraphicsSemaphoreCreateInfoPOM* pCreateInfo,
                                                            const VkAllocationCallbacks* pAllocator,
                                                            VkGraphicsSemaphorePOM* pSemaphore);
VKAPI_ATTR void VKAPI_CALL vkDestroyGraphicsSemaphorePOM(VkDevice device, VkGraphicsSemaphorePOM semaphore,
                                                         const VkAllocationCallbacks* pAllocator);
VKAPI_ATTR void VKAPI_CALL vkCmdGraphicsBarrierPOM(VkCommandBuffer commandBuffer, VkGraphicsBarrierPOM barrier);
VKAPI_ATTR void VKAPI_CALL vkCmdGraphicsSemaphorePPOM(VkCommandBuffer commandBuffer,
                                                      VkGraphicsSemaphorePOM semaphore);
VKAPI_ATTR void VKAPI_CALL vkCmdGraphicsSemaphoreVPOM(VkCommandBuffer commandBuffer,
                                                      VkGraphicsSemaphorePOM semaphore);
#endif

#ifdef __cplusplus
}
#endif

#endif /* VK_POMEGRANATE_PARALLEL_API_H_ */
