// Translation of a planned draw's Vulkan state into the machine's terms
// (draw_translation.h).
#include "expansion/draw_translation.h"

#include <algorithm>
#include <cstring>

namespace pom::expansion {
namespace {

geometry::CullMode cull_mode_of(VkCullModeFlags mode) {
  switch (mode) {
    case VK_CULL_MODE_FRONT_BIT: return geometry::CullMode::front;
    case VK_CULL_MODE_BACK_BIT: return geometry::CullMode::back;
    case VK_CULL_MODE_FRONT_AND_BACK: return geometry::CullMode::front_and_back;
    default: return geometry::CullMode::none;
  }
}

machine::StencilFace stencil_face_of(const VkStencilOpState& s) {
  machine::StencilFace f;
  f.fail_op = s.failOp;
  f.pass_op = s.passOp;
  f.depth_fail_op = s.depthFailOp;
  f.compare_op = s.compareOp;
  f.compare_mask = s.compareMask;
  f.write_mask = s.writeMask;
  f.reference = s.reference;
  return f;
}

}  // namespace


geometry::Topology topology_of(VkPrimitiveTopology t) {
  switch (t) {
    case VK_PRIMITIVE_TOPOLOGY_POINT_LIST: return geometry::Topology::point_list;
    case VK_PRIMITIVE_TOPOLOGY_LINE_LIST: return geometry::Topology::line_list;
    case VK_PRIMITIVE_TOPOLOGY_LINE_STRIP: return geometry::Topology::line_strip;
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP: return geometry::Topology::triangle_strip;
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN: return geometry::Topology::triangle_fan;
    case VK_PRIMITIVE_TOPOLOGY_LINE_LIST_WITH_ADJACENCY: return geometry::Topology::line_list_with_adjacency;
    case VK_PRIMITIVE_TOPOLOGY_LINE_STRIP_WITH_ADJACENCY: return geometry::Topology::line_strip_with_adjacency;
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST_WITH_ADJACENCY: return geometry::Topology::triangle_list_with_adjacency;
    case VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP_WITH_ADJACENCY: return geometry::Topology::triangle_strip_with_adjacency;
    case VK_PRIMITIVE_TOPOLOGY_PATCH_LIST: return geometry::Topology::patch_list;
    default: return geometry::Topology::triangle_list;
  }
}


geometry::IndexType index_type_of(VkIndexType type) {
  switch (type) {
    case VK_INDEX_TYPE_UINT32: return geometry::IndexType::uint32;
    case VK_INDEX_TYPE_UINT8_EXT: return geometry::IndexType::uint8;
    default: return geometry::IndexType::uint16;
  }


}

geometry::RasterState raster_state_of(const RenderPassPlan& plan, const PlannedDraw& draw,
                                      const TranslatedPipeline& translated) {
  const DrawState& d = draw.state;
  const RasterizationState& r = d.rasterization;
  geometry::RasterState s;
  s.rasterizer_discard = r.rasterizer_discard;
  s.polygon_mode = r.polygon_mode == VK_POLYGON_MODE_LINE    ? geometry::PolygonMode::line
                   : r.polygon_mode == VK_POLYGON_MODE_POINT ? geometry::PolygonMode::point
                                                             : geometry::PolygonMode::fill;
  s.unfilled_keeps_facing = translated.fragment_layout.reads_front_facing;
  s.cull_mode = cull_mode_of(r.cull_mode);
  s.front_face = r.front_face == VK_FRONT_FACE_CLOCKWISE ? geometry::FrontFace::clockwise
                                                         : geometry::FrontFace::counter_clockwise;
  s.depth_clip_enable = r.depth_clip;
  s.depth_zero_to_one = !d.negative_one_to_one;
  s.provoking_vertex = r.provoking_vertex_last ? geometry::ProvokingVertex::last : geometry::ProvokingVertex::first;
  s.line_mode = r.line_mode == VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT ? geometry::LineMode::bresenham
                : r.line_mode == VK_LINE_RASTERIZATION_MODE_RECTANGULAR_SMOOTH_EXT
                    ? geometry::LineMode::rectangular_smooth
                    : geometry::LineMode::rectangular;
  s.line_stipple_enable = r.line_stipple;
  s.line_stipple_factor = r.line_stipple_factor;
  s.line_stipple_pattern = r.line_stipple_pattern;  // VK_EXT_depth_clip_control: near plane -w, z scaled by (f - n) / 2
  s.depth_format = geometry::DepthFormat::none;
  if (plan.depth_attachment) {
    const VkFormat f = plan.depth_attachment->format;
    s.depth_format = f == VK_FORMAT_D16_UNORM           ? geometry::DepthFormat::unorm16
                     : f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_X8_D24_UNORM_PACK32
                         ? geometry::DepthFormat::unorm24
                     : f == VK_FORMAT_S8_UINT           ? geometry::DepthFormat::none
                                                        : geometry::DepthFormat::float32;
  }
  // Depth bias (lavapipe scales the constant by the format's minimum resolvable
  // difference, geometry/draw_region.cpp).
  s.depth_bias_enable = r.depth_bias;
  s.depth_bias_constant = r.depth_bias_constant;
  s.depth_bias_slope = r.depth_bias_slope;
  s.depth_bias_clamp = r.depth_bias_clamp;
  s.line_width = r.line_width;
  s.viewport = {d.viewport.x, d.viewport.y, d.viewport.width, d.viewport.height, d.viewport.minDepth, d.viewport.maxDepth};
  s.scissor_x = d.scissor.offset.x;
  s.scissor_y = d.scissor.offset.y;
  s.scissor_width = d.scissor.extent.width;
  s.scissor_height = d.scissor.extent.height;
  // gl_ViewportIndex picks among all of them (Vulkan: the counts are equal).
  if (translated.vertex_layout.viewport_index) {
    for (size_t i = 1; i < d.viewports.size() && i < d.scissors.size(); ++i) {
      const VkViewport& v = d.viewports[i];
      const VkRect2D& rect = d.scissors[i];
      s.extra_viewports.push_back({v.x, v.y, v.width, v.height, v.minDepth, v.maxDepth});
      s.extra_scissors.push_back({rect.offset.x, rect.offset.y, rect.extent.width, rect.extent.height});
    }
  }
  // lavapipe renders into the render area's far corner (its framebuffer state).
  s.framebuffer_width = std::min<uint32_t>(plan.framebuffer_width,
                                           uint32_t(plan.render_area.offset.x) + plan.render_area.extent.width);
  s.framebuffer_height = std::min<uint32_t>(plan.framebuffer_height,
                                            uint32_t(plan.render_area.offset.y) + plan.render_area.extent.height);
  return s;
}


machine::FragmentState fragment_state_of(const RenderPassPlan& plan, const PlannedDraw& draw) {
  const DrawState& d = draw.state;
  machine::FragmentState f;
  const VkPipelineDepthStencilStateCreateInfo& ds = d.depth_stencil;
  if (plan.depth_attachment && d.depth_stencil_present) {
    f.depth_test = ds.depthTestEnable;
    f.depth_write = ds.depthWriteEnable;
    f.depth_compare = ds.depthCompareOp;
    f.stencil_test = ds.stencilTestEnable;
    f.front = stencil_face_of(ds.front);
    f.back = stencil_face_of(ds.back);
  }
  f.min_depth = d.viewport.minDepth;
  f.max_depth = d.viewport.maxDepth;
  const ColorBlendState& cb = d.color_blend;
  for (size_t c = 0; c < cb.attachments.size() && c < f.attachments.size(); ++c) {
    const VkPipelineColorBlendAttachmentState& a = cb.attachments[c];
    machine::AttachmentBlend& b = f.attachments[c];
    b.enable = a.blendEnable;
    b.src_color = a.srcColorBlendFactor;
    b.dst_color = a.dstColorBlendFactor;
    b.color_op = a.colorBlendOp;
    b.src_alpha = a.srcAlphaBlendFactor;
    b.dst_alpha = a.dstAlphaBlendFactor;
    b.alpha_op = a.alphaBlendOp;
    b.write_mask = a.colorWriteMask;
  }
  f.logic_op_enable = cb.logic_op_enable;
  f.logic_op = cb.logic_op;
  for (int k = 0; k < 4; ++k) f.blend_constants[k] = d.blend_constants[k];
  return f;
}

machine::FramebufferFormats framebuffer_formats_of(const RenderPassPlan& plan) {
  machine::FramebufferFormats formats;
  formats.colors.clear();
  for (const PlannedAttachment& a : plan.color_attachments) formats.colors.push_back(a.format);
  formats.depth_stencil = plan.depth_attachment ? plan.depth_attachment->format : VK_FORMAT_UNDEFINED;
  // A draw blending with a second source: the fragment rings then carry it with the quads.
  for (const PlannedDraw& d : plan.draws)
    formats.dual_source = formats.dual_source || blends_with_second_source(d.state);
  return formats;
}

AppResources app_resources_of(const PlannedDraw& draw) {
  AppResources app;
  for (uint32_t s = 0; s < draw.descriptor_sets.size(); ++s)
    if (draw.descriptor_sets[s].set) app.sets.push_back({s, draw.descriptor_sets[s].set, draw.descriptor_sets[s].dynamic_offsets});
  app.push_descriptors = draw.push_descriptors;
  app.push_constants = draw.push_constants.bytes;
  return app;
}

VertexDraw vertex_draw_of(const PlannedDraw& draw, const DrawParameters& params, const AppResources& app) {
  VertexDraw v;
  v.app = app;
  for (const BoundVertexBuffer& b : draw.vertex_buffers) v.vertex_buffers.push_back({b.buffer, b.offset, 0});
  for (const VkVertexInputBindingDescription& b : draw.state.vertex_bindings)
    if (b.binding < v.vertex_buffers.size()) v.vertex_buffers[b.binding].stride = b.stride;
  v.indexed = params.indexed;
  v.index_buffer = draw.index_buffer.buffer;
  v.index_offset = draw.index_buffer.offset;
  v.index_type = draw.index_buffer.type;
  v.count = params.count;
  v.instance_count = params.instance_count;
  v.first = params.first;
  v.vertex_offset = params.vertex_offset;
  v.first_instance = params.first_instance;
  v.primitive_restart = draw.state.primitive_restart;
  return v;
}

// The draw calls of one planned draw: itself, the entries of a multi-draw, or the records
// of its indirect buffer as they are now (after every earlier command of the submission
// has executed), as many as its count buffer then says (at most maxDrawCount).
VkResult resolve_draw_calls(PomegranateDevice& pd, const DrawParameters& params, std::vector<DrawParameters>* out) {
  out->clear();
  if (params.multi) {
    *out = params.multi_draws;
    return VK_SUCCESS;
  }
  if (!params.indirect) {
    out->push_back(params);
    return VK_SUCCESS;
  }
  uint32_t draw_count = params.draw_count;
  if (params.count_buffer != VK_NULL_HANDLE && draw_count > 0) {
    std::vector<uint8_t> count_bytes;
    VkResult r = pd.read_buffer(params.count_buffer, params.count_offset, sizeof(uint32_t), &count_bytes);
    if (r != VK_SUCCESS) return r;
    uint32_t count = 0;
    std::memcpy(&count, count_bytes.data(), sizeof count);
    draw_count = std::min(count, draw_count);
  }
  if (draw_count == 0) return VK_SUCCESS;
  const VkDeviceSize record = params.indexed ? sizeof(VkDrawIndexedIndirectCommand) : sizeof(VkDrawIndirectCommand);
  const VkDeviceSize stride = draw_count > 1 ? params.indirect_stride : record;
  std::vector<uint8_t> bytes;
  VkResult r = pd.read_buffer(params.indirect_buffer, params.indirect_offset, stride * (draw_count - 1) + record, &bytes);
  if (r != VK_SUCCESS) return r;
  for (uint32_t i = 0; i < draw_count; ++i) {
    DrawParameters call = params;
    call.indirect = false;
    call.count_buffer = VK_NULL_HANDLE;
    const uint8_t* at = bytes.data() + i * stride;
    if (params.indexed) {
      VkDrawIndexedIndirectCommand c;
      std::memcpy(&c, at, sizeof c);
      call.count = c.indexCount;
      call.instance_count = c.instanceCount;
      call.first = c.firstIndex;
      call.vertex_offset = c.vertexOffset;
      call.first_instance = c.firstInstance;
    } else {
      VkDrawIndirectCommand c;
      std::memcpy(&c, at, sizeof c);
      call.count = c.vertexCount;
      call.instance_count = c.instanceCount;
      call.first = c.firstVertex;
      call.first_instance = c.firstInstance;
    }
    out->push_back(call);
  }
  return VK_SUCCESS;
}

}  // namespace pom::expansion
