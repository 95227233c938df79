// Tracking of the objects that describe how to render (pomegranate mode): shader modules,
// graphics pipelines, render passes and framebuffers, and destruction of descriptor set
// layouts (their creation is in compute_stage_layouts.cpp, which patches them). Every
// call goes down the chain unchanged; only what the driver created is tracked, and a
// destroyed handle is forgotten first, since the driver may hand the value out again.
#include <vector>

#include "entry_points.h"
#include "layer_state.h"
#include "tracking/pipeline_copy.h"
#include "tracking/pnext_chain.h"
#include "tracking/render_pass_copy.h"

namespace pom {
namespace {

DeviceState* device_of(VkDevice device) { return find_device(dispatch_key(device)); }

VKAPI_ATTR VkResult VKAPI_CALL CreateShaderModule(VkDevice device, const VkShaderModuleCreateInfo* info,
                                                  const VkAllocationCallbacks* allocator, VkShaderModule* module) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.CreateShaderModule(device, info, allocator, module);
  if (r == VK_SUCCESS) state->objects.shader_modules.insert(*module, copy_shader_module(*info));
  return r;
}

VKAPI_ATTR void VKAPI_CALL DestroyShaderModule(VkDevice device, VkShaderModule module,
                                               const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  state->objects.shader_modules.erase(module);
  state->dispatch.DestroyShaderModule(device, module, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateGraphicsPipelines(VkDevice device, VkPipelineCache cache, uint32_t count,
                                                       const VkGraphicsPipelineCreateInfo* infos,
                                                       const VkAllocationCallbacks* allocator, VkPipeline* pipelines) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.CreateGraphicsPipelines(device, cache, count, infos, allocator, pipelines);
  // Even when the call fails, the pipelines that were created are valid (the others are
  // VK_NULL_HANDLE), and the application will use and destroy them.
  for (uint32_t i = 0; i < count; ++i) {
    if (pipelines[i] != VK_NULL_HANDLE)
      state->objects.graphics_pipelines.insert(pipelines[i], copy_graphics_pipeline(state->objects, infos[i]));
  }
  return r;
}

VKAPI_ATTR void VKAPI_CALL DestroyPipeline(VkDevice device, VkPipeline pipeline, const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  state->objects.graphics_pipelines.erase(pipeline);
  state->dispatch.DestroyPipeline(device, pipeline, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateRenderPass(VkDevice device, const VkRenderPassCreateInfo* info,
                                                const VkAllocationCallbacks* allocator, VkRenderPass* pass) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.CreateRenderPass(device, info, allocator, pass);
  if (r == VK_SUCCESS) state->objects.render_passes.insert(*pass, copy_render_pass(*info));
  return r;
}

VKAPI_ATTR VkResult VKAPI_CALL CreateRenderPass2(VkDevice device, const VkRenderPassCreateInfo2* info,
                                                 const VkAllocationCallbacks* allocator, VkRenderPass* pass) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.CreateRenderPass2(device, info, allocator, pass);
  if (r == VK_SUCCESS) state->objects.render_passes.insert(*pass, copy_render_pass2(*info));
  return r;
}

VKAPI_ATTR void VKAPI_CALL DestroyRenderPass(VkDevice device, VkRenderPass pass, const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  state->objects.render_passes.erase(pass);
  state->dispatch.DestroyRenderPass(device, pass, allocator);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateFramebuffer(VkDevice device, const VkFramebufferCreateInfo* info,
                                                 const VkAllocationCallbacks* allocator, VkFramebuffer* framebuffer) {
  DeviceState* state = device_of(device);
  VkResult r = state->dispatch.CreateFramebuffer(device, info, allocator, framebuffer);
  if (r != VK_SUCCESS) return r;
  auto fb = std::make_shared<FramebufferState>();
  fb->render_pass = info->renderPass;
  fb->imageless = (info->flags & VK_FRAMEBUFFER_CREATE_IMAGELESS_BIT) != 0;
  // With IMAGELESS, pAttachments is ignored (and may be garbage).
  if (!fb->imageless && info->attachmentCount && info->pAttachments)
    fb->attachments.assign(info->pAttachments, info->pAttachments + info->attachmentCount);
  fb->width = info->width;
  fb->height = info->height;
  fb->layers = info->layers;
  state->objects.framebuffers.insert(*framebuffer, std::move(fb));
  return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyFramebuffer(VkDevice device, VkFramebuffer framebuffer,
                                              const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  state->objects.framebuffers.erase(framebuffer);
  state->dispatch.DestroyFramebuffer(device, framebuffer, allocator);
}

VKAPI_ATTR void VKAPI_CALL DestroyDescriptorSetLayout(VkDevice device, VkDescriptorSetLayout layout,
                                                      const VkAllocationCallbacks* allocator) {
  DeviceState* state = device_of(device);
  state->objects.descriptor_set_layouts.erase(layout);
  state->dispatch.DestroyDescriptorSetLayout(device, layout, allocator);
}

}  // namespace

PFN_vkCreateShaderModule const layer_CreateShaderModule = &CreateShaderModule;
PFN_vkDestroyShaderModule const layer_DestroyShaderModule = &DestroyShaderModule;
PFN_vkCreateGraphicsPipelines const layer_CreateGraphicsPipelines = &CreateGraphicsPipelines;
PFN_vkDestroyPipeline const layer_DestroyPipeline = &DestroyPipeline;
PFN_vkCreateRenderPass const layer_CreateRenderPass = &CreateRenderPass;
PFN_vkCreateRenderPass2 const layer_CreateRenderPass2 = &CreateRenderPass2;
PFN_vkDestroyRenderPass const layer_DestroyRenderPass = &DestroyRenderPass;
PFN_vkCreateFramebuffer const layer_CreateFramebuffer = &CreateFramebuffer;
PFN_vkDestroyFramebuffer const layer_DestroyFramebuffer = &DestroyFramebuffer;
PFN_vkDestroyDescriptorSetLayout const layer_DestroyDescriptorSetLayout = &DestroyDescriptorSetLayout;

}  // namespace pom
