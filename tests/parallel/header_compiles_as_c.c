/* The application header must be plain C, with and without prototypes. */
#include <vulkan/vulkan.h>
#include <vulkan/vk_pomegranate_parallel_api.h>

int pom_parallel_api_header_is_c(void) {
  VkParallelContextsSubmitInfoPOM info = {VK_STRUCTURE_TYPE_PARALLEL_CONTEXTS_SUBMIT_INFO_POM, 0};
  PFN_vkCmdGraphicsBarrierPOM barrier = 0;
  return info.pNext == 0 && barrier == 0;
}
