// Deep copy of a VkGraphicsPipelineCreateInfo into a GraphicsPipelineState (see
// pipeline_copy.h). The create info's sub-states are only read where the Vulkan spec says
// they are valid: an ignored pointer (e.g. pViewportState with rasterizer discard, or
// pDepthStencilState for a subpass without a depth/stencil attachment) may be garbage.
#include "tracking/pipeline_copy.h"

#include <cstdio>
#include <cstring>

#include "tracking/formats.h"
#include "tracking/pnext_chain.h"

namespace pom {
namespace {

// Flags that change nothing about what the pipeline renders.
constexpr VkPipelineCreateFlags kHarmlessFlags =
    VK_PIPELINE_CREATE_DISABLE_OPTIMIZATION_BIT | VK_PIPELINE_CREATE_ALLOW_DERIVATIVES_BIT |
    VK_PIPELINE_CREATE_DERIVATIVE_BIT | VK_PIPELINE_CREATE_FAIL_ON_PIPELINE_COMPILE_REQUIRED_BIT |
    VK_PIPELINE_CREATE_EARLY_RETURN_ON_FAILURE_BIT | VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR |
    VK_PIPELINE_CREATE_CAPTURE_INTERNAL_REPRESENTATIONS_BIT_KHR |
    // They only permit attachments in the feedback-loop layout (zink sets them on every
    // pipeline); a pass with one falls back (plan_attachments.cpp).
    VK_PIPELINE_CREATE_COLOR_ATTACHMENT_FEEDBACK_LOOP_BIT_EXT |
    VK_PIPELINE_CREATE_DEPTH_STENCIL_ATTACHMENT_FEEDBACK_LOOP_BIT_EXT;

void mark_unsupported(GraphicsPipelineState& p, const std::string& reason) {
  if (p.unsupported_reason.empty()) p.unsupported_reason = reason;
}

std::shared_ptr<const SpirvWords> copy_words(const VkShaderModuleCreateInfo& info) {
  auto words = std::make_shared<SpirvWords>(info.codeSize / sizeof(uint32_t));
  if (info.pCode && !words->empty()) std::memcpy(words->data(), info.pCode, words->size() * sizeof(uint32_t));
  return words;
}

void copy_stage(const ObjectTracker& objects, const VkPipelineShaderStageCreateInfo& in, GraphicsPipelineState& p) {
  ShaderStageState s;
  s.stage = in.stage;
  s.flags = in.flags;
  s.entry_point = in.pName ? in.pName : "";
  if (in.module != VK_NULL_HANDLE) {
    if (auto module = objects.shader_modules.find(in.module)) s.spirv = module->spirv;
    else mark_unsupported(p, "a shader module the layer did not see created");
  } else if (auto* inline_module = find_in_chain<VkShaderModuleCreateInfo>(
                 in.pNext, VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO)) {
    s.spirv = copy_words(*inline_module);
  } else {
    mark_unsupported(p, "a shader stage without SPIR-V (shader module identifier)");
  }
  if (const VkSpecializationInfo* spec = in.pSpecializationInfo) {
    if (spec->mapEntryCount && spec->pMapEntries)
      s.specialization_entries.assign(spec->pMapEntries, spec->pMapEntries + spec->mapEntryCount);
    if (spec->dataSize && spec->pData) {
      auto* bytes = static_cast<const uint8_t*>(spec->pData);
      s.specialization_data.assign(bytes, bytes + spec->dataSize);
    }
  }
  switch (in.stage) {
    case VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT:
    case VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT: p.has_tessellation = true; break;
    case VK_SHADER_STAGE_GEOMETRY_BIT: p.has_geometry = true; break;
    case VK_SHADER_STAGE_TASK_BIT_EXT:
    case VK_SHADER_STAGE_MESH_BIT_EXT: p.has_mesh = true; break;
    default: break;
  }
  p.stages.push_back(std::move(s));
}

void copy_vertex_input(const VkPipelineVertexInputStateCreateInfo& in, VertexInputState& out) {
  if (in.vertexBindingDescriptionCount && in.pVertexBindingDescriptions)
    out.bindings.assign(in.pVertexBindingDescriptions, in.pVertexBindingDescriptions + in.vertexBindingDescriptionCount);
  if (in.vertexAttributeDescriptionCount && in.pVertexAttributeDescriptions)
    out.attributes.assign(in.pVertexAttributeDescriptions,
                          in.pVertexAttributeDescriptions + in.vertexAttributeDescriptionCount);
  if (auto* divisor = find_in_chain<VkPipelineVertexInputDivisorStateCreateInfoEXT>(
          in.pNext, VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_DIVISOR_STATE_CREATE_INFO_EXT)) {
    if (divisor->vertexBindingDivisorCount && divisor->pVertexBindingDivisors)
      out.divisors.assign(divisor->pVertexBindingDivisors,
                          divisor->pVertexBindingDivisors + divisor->vertexBindingDivisorCount);
  }
}

void copy_rasterization(const VkPipelineRasterizationStateCreateInfo& in, RasterizationState& out) {
  out.depth_clamp = in.depthClampEnable;
  out.rasterizer_discard = in.rasterizerDiscardEnable;
  out.polygon_mode = in.polygonMode;
  out.cull_mode = in.cullMode;
  out.front_face = in.frontFace;
  out.depth_bias = in.depthBiasEnable;
  out.depth_bias_constant = in.depthBiasConstantFactor;
  out.depth_bias_clamp = in.depthBiasClamp;
  out.depth_bias_slope = in.depthBiasSlopeFactor;
  out.line_width = in.lineWidth;
  out.depth_clip = !in.depthClampEnable;
  out.has_extensions = false;
  for (auto* s = static_cast<const VkBaseInStructure*>(in.pNext); s; s = s->pNext) {
    switch (s->sType) {
      case VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_DEPTH_CLIP_STATE_CREATE_INFO_EXT:
        out.depth_clip = reinterpret_cast<const VkPipelineRasterizationDepthClipStateCreateInfoEXT*>(s)->depthClipEnable;
        out.depth_clip_explicit = true;
        break;
      case VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_PROVOKING_VERTEX_STATE_CREATE_INFO_EXT:
        out.provoking_vertex_last =
            reinterpret_cast<const VkPipelineRasterizationProvokingVertexStateCreateInfoEXT*>(s)->provokingVertexMode ==
            VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT;
        break;
      case VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_LINE_STATE_CREATE_INFO_EXT: {
        auto* line = reinterpret_cast<const VkPipelineRasterizationLineStateCreateInfoEXT*>(s);
        out.line_mode = line->lineRasterizationMode;
        out.line_stipple = line->stippledLineEnable;
        out.line_stipple_factor = line->lineStippleFactor;
        out.line_stipple_pattern = line->lineStipplePattern;
        break;
      }
      default: out.has_extensions = true;
    }
  }
}

void copy_viewports(const VkPipelineViewportStateCreateInfo& in, const GraphicsPipelineState& p, ViewportState& out) {
  out.viewport_count = in.viewportCount;
  out.scissor_count = in.scissorCount;
  for (auto* s = static_cast<const VkBaseInStructure*>(in.pNext); s; s = s->pNext) {
    if (s->sType == VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_DEPTH_CLIP_CONTROL_CREATE_INFO_EXT)
      out.negative_one_to_one =
          reinterpret_cast<const VkPipelineViewportDepthClipControlCreateInfoEXT*>(s)->negativeOneToOne;
    else
      out.has_extensions = true;
  }
  if (!p.is_dynamic(VK_DYNAMIC_STATE_VIEWPORT) && in.pViewports)
    out.viewports.assign(in.pViewports, in.pViewports + in.viewportCount);
  if (!p.is_dynamic(VK_DYNAMIC_STATE_SCISSOR) && in.pScissors)
    out.scissors.assign(in.pScissors, in.pScissors + in.scissorCount);
}

void copy_multisample(const VkPipelineMultisampleStateCreateInfo& in, MultisampleState& out) {
  out.samples = in.rasterizationSamples;
  out.sample_shading = in.sampleShadingEnable;
  out.min_sample_shading = in.minSampleShading;
  if (in.pSampleMask) {
    uint32_t words = (static_cast<uint32_t>(in.rasterizationSamples) + 31) / 32;
    out.sample_mask.assign(in.pSampleMask, in.pSampleMask + words);
  }
  out.alpha_to_coverage = in.alphaToCoverageEnable;
  out.alpha_to_one = in.alphaToOneEnable;
}

void copy_color_blend(const VkPipelineColorBlendStateCreateInfo& in, ColorBlendState& out) {
  out.present = true;
  out.logic_op_enable = in.logicOpEnable;
  out.logic_op = in.logicOp;
  if (in.attachmentCount && in.pAttachments) {
    out.attachments.assign(in.pAttachments, in.pAttachments + in.attachmentCount);
  } else {
    // pAttachments may be null when blend enable, equation and write mask are all dynamic
    // (VK_EXT_extended_dynamic_state3): the draw's dynamic values fill them in.
    out.attachments.assign(in.attachmentCount, VkPipelineColorBlendAttachmentState{});
  }
  std::memcpy(out.blend_constants, in.blendConstants, sizeof(out.blend_constants));
  out.has_extensions = false;
  for (auto* s = static_cast<const VkBaseInStructure*>(in.pNext); s; s = s->pNext) {
    if (s->sType == VK_STRUCTURE_TYPE_PIPELINE_COLOR_WRITE_CREATE_INFO_EXT) {
      auto* write = reinterpret_cast<const VkPipelineColorWriteCreateInfoEXT*>(s);
      out.color_write_enables = 0;
      for (uint32_t c = 0; c < write->attachmentCount && c < 32; ++c)
        if (write->pColorWriteEnables[c]) out.color_write_enables |= 1u << c;
    } else {
      out.has_extensions = true;
    }
  }
}

// Fills p.target; returns false when the attachments cannot be known (the render pass
// was not tracked), in which case the attachment-dependent states must not be read.
bool copy_target(const ObjectTracker& objects, const VkGraphicsPipelineCreateInfo& info, GraphicsPipelineState& p,
                 bool* has_depth_stencil) {
  PipelineRenderingTarget& t = p.target;
  *has_depth_stencil = false;
  if (info.renderPass != VK_NULL_HANDLE) {
    t.render_pass = info.renderPass;
    t.subpass = info.subpass;
    auto pass = objects.render_passes.find(info.renderPass);
    if (!pass || info.subpass >= pass->subpasses.size()) {
      mark_unsupported(p, "a render pass the layer did not see created");
      return false;
    }
    const RenderPassState::Subpass& sub = pass->subpasses[info.subpass];
    for (const RenderPassState::Reference& r : sub.colors)
      t.color_formats.push_back(r.attachment < pass->attachments.size() ? pass->attachments[r.attachment].format
                                                                         : VK_FORMAT_UNDEFINED);
    if (sub.depth_stencil.attachment < pass->attachments.size()) {
      VkFormat f = pass->attachments[sub.depth_stencil.attachment].format;
      // As VkPipelineRenderingCreateInfo would say it: a combined format is both.
      if (format_has_depth(f)) t.depth_format = f;
      if (format_has_stencil(f)) t.stencil_format = f;
      *has_depth_stencil = true;
    }
    t.view_mask = sub.view_mask;
    return true;
  }
  if (auto* rendering = find_in_chain<VkPipelineRenderingCreateInfo>(info.pNext,
                                                                     VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO)) {
    t.view_mask = rendering->viewMask;
    if (rendering->colorAttachmentCount && rendering->pColorAttachmentFormats)
      t.color_formats.assign(rendering->pColorAttachmentFormats,
                             rendering->pColorAttachmentFormats + rendering->colorAttachmentCount);
    t.depth_format = rendering->depthAttachmentFormat;
    t.stencil_format = rendering->stencilAttachmentFormat;
    *has_depth_stencil = t.depth_format != VK_FORMAT_UNDEFINED || t.stencil_format != VK_FORMAT_UNDEFINED;
  }
  return true;
}

}  // namespace

std::shared_ptr<const GraphicsPipelineState> copy_graphics_pipeline(const ObjectTracker& objects,
                                                                    const VkGraphicsPipelineCreateInfo& info) {
  auto p = std::make_shared<GraphicsPipelineState>();
  p->flags = info.flags;
  p->layout = info.layout;
  p->layout_state = objects.pipeline_layouts.find(info.layout);

  // A library or a pipeline linked from libraries has its state spread over several
  // create infos; this version does not put them together.
  if (info.flags & VK_PIPELINE_CREATE_LIBRARY_BIT_KHR) {
    mark_unsupported(*p, "a pipeline library");
    return p;
  }
  if (auto* libs = find_in_chain<VkPipelineLibraryCreateInfoKHR>(info.pNext,
                                                                 VK_STRUCTURE_TYPE_PIPELINE_LIBRARY_CREATE_INFO_KHR)) {
    if (libs->libraryCount > 0) {
      mark_unsupported(*p, "a pipeline linked from pipeline libraries");
      return p;
    }
  }
  if (info.flags & ~kHarmlessFlags) {
    char text[96];
    std::snprintf(text, sizeof(text), "pipeline create flags 0x%x", static_cast<unsigned>(info.flags & ~kHarmlessFlags));
    mark_unsupported(*p, text);
  }

  for (uint32_t i = 0; i < info.stageCount; ++i) copy_stage(objects, info.pStages[i], *p);
  if (info.pDynamicState && info.pDynamicState->dynamicStateCount && info.pDynamicState->pDynamicStates) {
    p->dynamic_states.assign(info.pDynamicState->pDynamicStates,
                             info.pDynamicState->pDynamicStates + info.pDynamicState->dynamicStateCount);
  }

  if (!p->has_mesh) {
    if (!p->is_dynamic(VK_DYNAMIC_STATE_VERTEX_INPUT_EXT) && info.pVertexInputState)
      copy_vertex_input(*info.pVertexInputState, p->vertex_input);
    if (info.pInputAssemblyState) {
      p->input_assembly.topology = info.pInputAssemblyState->topology;
      p->input_assembly.primitive_restart = info.pInputAssemblyState->primitiveRestartEnable;
    } else {
      mark_unsupported(*p, "no input assembly state");
    }
  }
  if (p->has_tessellation && info.pTessellationState)
    p->tessellation_patch_control_points = info.pTessellationState->patchControlPoints;

  if (!info.pRasterizationState) {
    mark_unsupported(*p, "no rasterization state");
    return p;
  }
  copy_rasterization(*info.pRasterizationState, p->rasterization);
  const bool discard = p->rasterization.rasterizer_discard && !p->is_dynamic(VK_DYNAMIC_STATE_RASTERIZER_DISCARD_ENABLE);

  bool has_depth_stencil = false;
  const bool attachments_known = copy_target(objects, info, *p, &has_depth_stencil);
  if (discard) return p;  // the remaining states are ignored by Vulkan (and may be garbage)

  if (info.pViewportState) copy_viewports(*info.pViewportState, *p, p->viewport);
  if (info.pMultisampleState) copy_multisample(*info.pMultisampleState, p->multisample);
  if (!attachments_known) return p;
  if (has_depth_stencil && info.pDepthStencilState) {
    p->depth_stencil.present = true;
    p->depth_stencil.info = *info.pDepthStencilState;
    p->depth_stencil.info.pNext = nullptr;
  }
  if (!p->target.color_formats.empty() && info.pColorBlendState) copy_color_blend(*info.pColorBlendState, p->color_blend);
  return p;
}

std::shared_ptr<const ShaderModuleState> copy_shader_module(const VkShaderModuleCreateInfo& info) {
  auto module = std::make_shared<ShaderModuleState>();
  module->spirv = copy_words(info);
  return module;
}

std::shared_ptr<const DescriptorSetLayoutState> copy_descriptor_set_layout(const VkDescriptorSetLayoutCreateInfo& info) {
  auto layout = std::make_shared<DescriptorSetLayoutState>();
  layout->flags = info.flags;
  auto* binding_flags = find_in_chain<VkDescriptorSetLayoutBindingFlagsCreateInfo>(
      info.pNext, VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_BINDING_FLAGS_CREATE_INFO);
  for (uint32_t i = 0; i < info.bindingCount; ++i) {
    const VkDescriptorSetLayoutBinding& in = info.pBindings[i];
    DescriptorSetLayoutState::Binding b;
    b.binding = in.binding;
    b.type = in.descriptorType;
    b.count = in.descriptorCount;
    b.stages = in.stageFlags;
    const bool sampler_type =
        in.descriptorType == VK_DESCRIPTOR_TYPE_SAMPLER || in.descriptorType == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    if (sampler_type && in.pImmutableSamplers)  // ignored for other types
      b.immutable_samplers.assign(in.pImmutableSamplers, in.pImmutableSamplers + in.descriptorCount);
    if (binding_flags && binding_flags->bindingCount == info.bindingCount && binding_flags->pBindingFlags)
      b.flags = binding_flags->pBindingFlags[i];
    layout->bindings.push_back(std::move(b));
  }
  return layout;
}

std::shared_ptr<const PipelineLayoutState> copy_pipeline_layout(const ObjectTracker& objects,
                                                                const VkPipelineLayoutCreateInfo& info) {
  auto layout = std::make_shared<PipelineLayoutState>();
  for (uint32_t i = 0; i < info.setLayoutCount; ++i) {
    layout->set_layouts.push_back(info.pSetLayouts[i]);
    layout->set_layout_states.push_back(objects.descriptor_set_layouts.find(info.pSetLayouts[i]));
  }
  if (info.pushConstantRangeCount && info.pPushConstantRanges)
    layout->push_constant_ranges.assign(info.pPushConstantRanges, info.pPushConstantRanges + info.pushConstantRangeCount);
  return layout;
}

}  // namespace pom
