// Transform-feedback reference and translated-run helpers for the vertex tests.
#include "xfb_capture.h"

#include <cstring>
#include <stdexcept>

#include "shader/interface_rewriter.h"
#include "shader/spirv_module.h"

namespace pom::shader_test {
namespace {

using pom::shader::Instruction;
using pom::shader::SpirvModule;

// Capture word -> layout word, in the order outputs are decorated below.
struct XfbPlan {
  std::vector<std::pair<uint32_t, uint32_t>> words;  // (capture word, layout word)
  uint32_t capture_stride = 0;                       // words
};

XfbPlan plan_and_decorate(SpirvModule& module, const records::VertexLayout& layout) {
  SpirvModule copy = module;
  pom::shader::RewriteOutcome reflected =
      pom::shader::rewrite_interface(copy, spv::ExecutionModel::Vertex, "main");
  if (!reflected.ok) throw std::runtime_error("xfb reflection: " + reflected.message);
  XfbPlan plan;
  uint32_t cursor = 0;
  std::vector<uint32_t> decorated_variables;
  for (const auto& var : reflected.interface.variables) {
    if (var.is_input) continue;
    uint32_t struct_type = 0;
    if (!var.builtins.empty() && !var.builtins[0].access.empty()) {
      const Instruction* v = module.definition(var.id);
      struct_type = module.definition(v->operands[0])->operands[2];
    }
    for (const auto& b : var.builtins) {
      if (!b.used) continue;
      uint32_t count = 0, target = 0;
      switch (b.builtin) {
        case spv::BuiltIn::Position: count = 4; target = records::kVertexWordPosition; break;
        case spv::BuiltIn::PointSize: count = 1; target = records::kVertexWordPointSize; break;
        case spv::BuiltIn::ClipDistance: count = b.array_size; target = records::kVertexWordDistances; break;
        case spv::BuiltIn::CullDistance: count = b.array_size; target = layout.cull_offset(); break;
        default: continue;
      }
      if (struct_type) {
        uint32_t member = uint32_t(std::stoul(b.access.substr(2)));
        module.insert_in_section(pom::shader::Section::annotation,
                                 Instruction(spv::Op::OpMemberDecorate,
                                             {struct_type, member, uint32_t(spv::Decoration::Offset), cursor * 4}));
      } else {
        module.add_decoration(var.id, spv::Decoration::Offset, {cursor * 4});
      }
      for (uint32_t i = 0; i < count; ++i) plan.words.push_back({cursor + i, target + i});
      cursor += count;
    }
    if (!var.leaves.empty()) {
      module.add_decoration(var.id, spv::Decoration::Offset, {cursor * 4});
      for (const auto& leaf : var.leaves) {
        for (uint32_t i = 0; i < leaf.count; ++i)
          plan.words.push_back({cursor + i, layout.varyings_offset() + 4 * leaf.location + leaf.component + i});
        cursor += leaf.count;
      }
    }
    decorated_variables.push_back(var.id);
  }
  plan.capture_stride = cursor;
  for (uint32_t id : decorated_variables) {
    module.add_decoration(id, spv::Decoration::XfbBuffer, {0});
    module.add_decoration(id, spv::Decoration::XfbStride, {cursor * 4});
  }
  module.add_capability(spv::Capability::TransformFeedback);
  uint32_t entry = 0;
  for (const Instruction& inst : module.instructions())
    if (inst.opcode == spv::Op::OpEntryPoint) entry = inst.operands[1];
  module.insert_in_section(pom::shader::Section::execution_mode,
                           Instruction(spv::Op::OpExecutionMode, {entry, uint32_t(spv::ExecutionMode::Xfb)}));
  return plan;
}

}  // namespace

std::vector<uint32_t> capture_native(ShaderGpu& gpu, const std::vector<uint32_t>& vertex_spirv,
                                     const records::VertexLayout& layout, const pom::shader::VertexInputState& input,
                                     const std::vector<std::vector<uint8_t>>& vertex_buffers, const VertexDraw& draw,
                                     const AppResources& app) {
  VkPipelineLayout pipeline_layout =
      app.native_layout ? app.native_layout : gpu.pipeline_layout(app.set_layouts, app.push_ranges);
  SpirvModule module;
  std::string error;
  if (!module.parse(vertex_spirv.data(), vertex_spirv.size(), &error)) throw std::runtime_error(error);
  XfbPlan plan = plan_and_decorate(module, layout);
  std::vector<uint32_t> xfb_spirv = module.serialize();
  VkShaderModule vs = gpu.shader(xfb_spirv.data(), xfb_spirv.size() * 4);

  VkPipelineShaderStageCreateInfo stage{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  stage.stage = VK_SHADER_STAGE_VERTEX_BIT;
  stage.module = vs;
  stage.pName = "main";
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = uint32_t(input.bindings.size());
  vi.pVertexBindingDescriptions = input.bindings.data();
  vi.vertexAttributeDescriptionCount = uint32_t(input.attributes.size());
  vi.pVertexAttributeDescriptions = input.attributes.data();
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
  VkViewport viewport{0, 0, 16, 16, 0, 1};
  VkRect2D scissor{{0, 0}, {16, 16}};
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.pViewports = &viewport;
  vp.scissorCount = 1;
  vp.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.rasterizerDiscardEnable = VK_TRUE;
  rs.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.stageCount = 1;
  info.pStages = &stage;
  info.pVertexInputState = &vi;
  info.pInputAssemblyState = &ia;
  info.pViewportState = &vp;
  info.pRasterizationState = &rs;
  info.pMultisampleState = &ms;
  info.layout = pipeline_layout;
  VkPipeline pipeline;
  SHADER_TEST_VK(vkCreateGraphicsPipelines(gpu.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  VkDevice device = gpu.device();
  gpu.defer([device, pipeline] { vkDestroyPipeline(device, pipeline, nullptr); });

  const uint32_t total = draw.vertex_count * draw.instance_count;
  GpuBuffer capture = gpu.buffer(VkDeviceSize(std::max(1u, total)) * plan.capture_stride * 4 + 16,
                                 VK_BUFFER_USAGE_TRANSFORM_FEEDBACK_BUFFER_BIT_EXT);
  std::vector<GpuBuffer> vbs;
  for (const auto& bytes : vertex_buffers)
    vbs.push_back(gpu.buffer(bytes.size(), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, bytes.data()));
  GpuBuffer index_buffer;
  if (!draw.indices.empty()) {
    std::vector<uint8_t> bytes;
    for (uint32_t i : draw.indices) {
      if (draw.index_type == VK_INDEX_TYPE_UINT16) {
        uint16_t v = uint16_t(i);
        bytes.insert(bytes.end(), reinterpret_cast<uint8_t*>(&v), reinterpret_cast<uint8_t*>(&v) + 2);
      } else {
        bytes.insert(bytes.end(), reinterpret_cast<uint8_t*>(&i), reinterpret_cast<uint8_t*>(&i) + 4);
      }
    }
    bytes.resize((bytes.size() + 3) & ~size_t(3));
    index_buffer = gpu.buffer(bytes.size(), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, bytes.data());
  }
  auto begin_xfb = reinterpret_cast<PFN_vkCmdBeginTransformFeedbackEXT>(
      vkGetDeviceProcAddr(device, "vkCmdBeginTransformFeedbackEXT"));
  auto end_xfb =
      reinterpret_cast<PFN_vkCmdEndTransformFeedbackEXT>(vkGetDeviceProcAddr(device, "vkCmdEndTransformFeedbackEXT"));
  auto bind_xfb = reinterpret_cast<PFN_vkCmdBindTransformFeedbackBuffersEXT>(
      vkGetDeviceProcAddr(device, "vkCmdBindTransformFeedbackBuffersEXT"));
  gpu.run([&](VkCommandBuffer cmd) {
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = scissor;
    ri.layerCount = 1;
    vkCmdBeginRendering(cmd, &ri);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    if (app.set)
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout, 0, 1, &app.set,
                              uint32_t(app.dynamic_offsets.size()), app.dynamic_offsets.data());
    if (!app.push_constants.empty())
      vkCmdPushConstants(cmd, pipeline_layout, app.push_ranges[0].stageFlags, 0, uint32_t(app.push_constants.size()),
                         app.push_constants.data());
    for (uint32_t b = 0; b < vbs.size(); ++b) {
      VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(cmd, input.bindings[b].binding, 1, &vbs[b].buffer, &offset);
    }
    VkDeviceSize zero = 0, size = capture.size;
    bind_xfb(cmd, 0, 1, &capture.buffer, &zero, &size);
    begin_xfb(cmd, 0, 0, nullptr, nullptr);
    if (draw.indices.empty()) {
      vkCmdDraw(cmd, draw.vertex_count, draw.instance_count, draw.first_vertex, draw.first_instance);
    } else {
      vkCmdBindIndexBuffer(cmd, index_buffer.buffer, 0, draw.index_type);
      vkCmdDrawIndexed(cmd, draw.vertex_count, draw.instance_count, 0, draw.vertex_offset, draw.first_instance);
    }
    end_xfb(cmd, 0, 0, nullptr, nullptr);
    vkCmdEndRendering(cmd);
  });
  // Spread the capture into the post-transform layout (uncaptured words stay 0).
  std::vector<uint32_t> out(size_t(total) * layout.stride(), 0u);
  const uint32_t* words = static_cast<const uint32_t*>(capture.mapped);
  for (uint32_t v = 0; v < total; ++v)
    for (const auto& [from, to] : plan.words) out[size_t(v) * layout.stride() + to] = words[size_t(v) * plan.capture_stride + from];
  return out;
}

std::vector<bool> captured_words(const std::vector<uint32_t>& vertex_spirv, const records::VertexLayout& layout) {
  SpirvModule module;
  std::string error;
  if (!module.parse(vertex_spirv.data(), vertex_spirv.size(), &error)) throw std::runtime_error(error);
  XfbPlan plan = plan_and_decorate(module, layout);
  std::vector<bool> mask(layout.stride(), false);
  for (const auto& [from, to] : plan.words) mask[to] = true;
  return mask;
}

std::vector<uint32_t> run_translated(ShaderGpu& gpu, const std::vector<uint32_t>& compute_spirv,
                                     const records::VertexLayout& layout, const pom::shader::VertexInputState& input,
                                     const std::vector<std::vector<uint8_t>>& vertex_buffers, const VertexDraw& draw,
                                     const AppResources& app) {
  using pom::shader::VertexDrawParams;
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  for (uint32_t b = 0; b < 3; ++b)
    bindings.push_back({b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  for (const auto& vb : input.bindings)
    bindings.push_back({3 + vb.binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
  VkDescriptorSetLayout layer_layout = gpu.set_layout(bindings);
  std::vector<VkDescriptorSetLayout> sets = app.set_layouts;
  sets.push_back(layer_layout);
  VkPipelineLayout pipeline_layout = gpu.pipeline_layout(sets, app.push_ranges);
  VkPipeline pipeline = gpu.compute_pipeline(compute_spirv, pipeline_layout);

  VertexDrawParams params;
  params.vertex_count = draw.vertex_count;
  params.instance_count = draw.instance_count;
  params.first_vertex = draw.first_vertex;
  params.vertex_offset = draw.vertex_offset;
  params.first_instance = draw.first_instance;
  params.index_size = draw.indices.empty() ? 0 : draw.index_type == VK_INDEX_TYPE_UINT16 ? 2 : 4;
  for (const VkVertexInputBindingDescription& b : input.bindings) params.binding_stride[b.binding] = b.stride;
  std::vector<uint8_t> index_bytes(4, 0);
  if (!draw.indices.empty()) {
    index_bytes.clear();
    for (uint32_t i : draw.indices)
      for (uint32_t b = 0; b < params.index_size; ++b) index_bytes.push_back(uint8_t(i >> (8 * b)));
    index_bytes.resize((index_bytes.size() + 3) & ~size_t(3));
  }
  const uint32_t total = draw.vertex_count * draw.instance_count;
  VkDescriptorSet set = gpu.descriptor_set(layer_layout);
  GpuBuffer params_buffer = gpu.buffer(sizeof(params), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, &params);
  GpuBuffer index_buffer = gpu.buffer(index_bytes.size(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, index_bytes.data());
  GpuBuffer out = gpu.buffer(VkDeviceSize(std::max(1u, total)) * layout.stride() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  gpu.write_buffer(set, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, params_buffer);
  gpu.write_buffer(set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, index_buffer);
  gpu.write_buffer(set, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, out);
  for (size_t b = 0; b < vertex_buffers.size(); ++b) {
    std::vector<uint8_t> bytes = vertex_buffers[b];
    bytes.resize((bytes.size() + 3) & ~size_t(3));
    GpuBuffer vb = gpu.buffer(bytes.size(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, bytes.data());
    gpu.write_buffer(set, 3 + input.bindings[b].binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, vb);
  }
  gpu.run([&](VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    if (app.set)
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout, 0, 1, &app.set,
                              uint32_t(app.dynamic_offsets.size()), app.dynamic_offsets.data());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout, uint32_t(app.set_layouts.size()), 1,
                            &set, 0, nullptr);
    if (!app.push_constants.empty())
      vkCmdPushConstants(cmd, pipeline_layout, app.push_ranges[0].stageFlags, 0, uint32_t(app.push_constants.size()),
                         app.push_constants.data());
    vkCmdDispatch(cmd, (total + 63) / 64, 1, 1);
  });
  std::vector<uint32_t> words(size_t(total) * layout.stride());
  std::memcpy(words.data(), out.mapped, words.size() * 4);
  return words;
}

}  // namespace pom::shader_test
