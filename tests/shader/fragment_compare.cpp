// Native and translated fragment runs and their image comparison (see fragment_compare.h).
#include "fragment_compare.h"

#include <cstring>
#include <sstream>
#include <stdexcept>

#include "records/fragment_records.h"
#include "records/quad_records.h"
#include "records/texture_records.h"

namespace pom::shader_test {
namespace {

using pom::shader::FragmentOutputLayout;
using pom::shader::ScalarKind;

constexpr uint32_t kVertexStride = 16 * (1 + kReferenceSlots);

VkFormat target_format(ScalarKind kind) {
  return kind == ScalarKind::i32   ? VK_FORMAT_R32G32B32A32_SINT
         : kind == ScalarKind::u32 ? VK_FORMAT_R32G32B32A32_UINT
                                   : VK_FORMAT_R32G32B32A32_SFLOAT;
}

// A pass-through vertex shader declaring exactly the fragment shader's inputs, each fed
// from the scene's varying bits without arithmetic.
std::string native_vertex_glsl(const pom::shader::ShaderInterface& iface, float point_size) {
  std::ostringstream g;
  g << "#version 450\nlayout(location = 0) in vec4 pom_position;\n";
  for (uint32_t s = 0; s < kReferenceSlots; ++s) g << "layout(location = " << 1 + s << ") in vec4 pom_slot" << s << ";\n";
  std::ostringstream body;
  uint32_t k = 0;
  for (const auto& ref : iface.leaves(true)) {
    const auto& leaf = *ref.leaf;
    if (leaf.location >= kReferenceSlots) throw std::runtime_error("scene carries too few varying slots");
    const char* qualifier = leaf.interpolation == pom::shader::Interpolation::flat            ? "flat "
                            : leaf.interpolation == pom::shader::Interpolation::noperspective ? "noperspective "
                                                                                             : "";
    std::string prefix = leaf.kind == ScalarKind::i32 ? "i" : leaf.kind == ScalarKind::u32 ? "u" : "";
    std::string type = leaf.count == 1 ? (leaf.kind == ScalarKind::i32   ? "int"
                                          : leaf.kind == ScalarKind::u32 ? "uint"
                                                                         : "float")
                                       : prefix + "vec" + std::to_string(leaf.count);
    std::string source = "pom_slot" + std::to_string(leaf.location) + "." +
                         std::string("xyzw").substr(leaf.component, leaf.count);
    if (leaf.kind == ScalarKind::i32) source = "floatBitsToInt(" + source + ")";
    if (leaf.kind == ScalarKind::u32) source = "floatBitsToUint(" + source + ")";
    g << "layout(location = " << leaf.location << ", component = " << leaf.component << ") " << qualifier << "out "
      << type << " pom_out" << k << ";\n";
    body << "  pom_out" << k << " = " << source << ";\n";
    ++k;
  }
  if (point_size > 0.0f) {
    uint32_t size_bits;
    std::memcpy(&size_bits, &point_size, 4);
    body << "  gl_PointSize = uintBitsToFloat(" << size_bits << "u);\n";
  }
  g << "void main() {\n  gl_Position = pom_position;\n" << body.str() << "}\n";
  return g.str();
}

std::vector<float> vertex_data(const Scene& scene) {
  std::vector<float> data;
  for (const SceneVertex& v : scene.vertices) {
    data.insert(data.end(), v.clip, v.clip + 4);
    for (uint32_t s = 0; s < kReferenceSlots; ++s)
      for (uint32_t c = 0; c < 4; ++c) {
        float f;
        std::memcpy(&f, &v.slots[s][c], 4);
        data.push_back(f);
      }
  }
  return data;
}

GpuImage mip_texture(ShaderGpu& gpu) {
  // 256x256, 9 levels; every level has its own colour scheme (G = 28 * level) over a
  // hash pattern, so a wrong LOD or filter weight shows in the image.
  std::vector<std::vector<uint8_t>> levels;
  for (uint32_t level = 0, size = 256; size >= 1; ++level, size /= 2) {
    std::vector<uint8_t> texels(size_t(size) * size * 4);
    for (uint32_t j = 0; j < size; ++j)
      for (uint32_t i = 0; i < size; ++i) {
        uint32_t h = (i * 73856093u) ^ (j * 19349663u) ^ (level * 83492791u);
        h = (h ^ (h >> 13)) * 0x5bd1e995u;
        uint8_t* t = &texels[(size_t(j) * size + i) * 4];
        t[0] = uint8_t(h >> 24);
        t[1] = uint8_t(28 * level);
        t[2] = uint8_t(((i ^ j) * 7 + level * 31) & 255);
        t[3] = uint8_t(255 - 20 * level);
      }
    levels.push_back(std::move(texels));
  }
  return gpu.texture(VK_FORMAT_R8G8B8A8_UNORM, 256, 256, levels);
}

GpuImage mip_cube(ShaderGpu& gpu) {
  // 64x64 per face, 7 levels: G = 28 * level as in mip_texture, B tells the face apart.
  std::vector<std::vector<std::vector<uint8_t>>> faces(6);
  for (uint32_t f = 0; f < 6; ++f)
    for (uint32_t level = 0, size = 64; size >= 1; ++level, size /= 2) {
      std::vector<uint8_t> texels(size_t(size) * size * 4);
      for (uint32_t j = 0; j < size; ++j)
        for (uint32_t i = 0; i < size; ++i) {
          uint32_t h = (i * 73856093u) ^ (j * 19349663u) ^ (level * 83492791u) ^ (f * 2654435761u);
          h = (h ^ (h >> 13)) * 0x5bd1e995u;
          uint8_t* t = &texels[(size_t(j) * size + i) * 4];
          t[0] = uint8_t(h >> 24);
          t[1] = uint8_t(28 * level);
          t[2] = uint8_t(f * 40 + ((i + j) & 31));
          t[3] = uint8_t(255 - 20 * level);
        }
      faces[f].push_back(std::move(texels));
    }
  return gpu.cube_texture(VK_FORMAT_R8G8B8A8_UNORM, 64, faces);
}

std::vector<float> uniform_values() {
  std::vector<float> uniforms(64);
  for (uint32_t i = 0; i < 64; ++i) uniforms[i] = float((i * 37) % 17) / 16.0f - 0.5f;
  return uniforms;
}

// Binds (or pushes) the app's set 0 at `bind_point`.
void bind_app_set(ShaderGpu& gpu, VkCommandBuffer cmd, VkPipelineBindPoint bind_point, VkPipelineLayout layout,
                  FragmentResources& res) {
  if (!res.push_descriptors) {
    vkCmdBindDescriptorSets(cmd, bind_point, layout, 0, 1, &res.set, 1, &res.dynamic_offset);
    return;
  }
  size_t image = 0, buffer = 0;
  for (VkWriteDescriptorSet& w : res.push_writes) {
    const bool is_image = w.descriptorType == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = is_image ? &res.push_images[image++] : nullptr;
    w.pBufferInfo = is_image ? nullptr : &res.push_buffers[buffer++];
  }
  gpu.push_descriptor_set()(cmd, bind_point, layout, 0, uint32_t(res.push_writes.size()), res.push_writes.data());
}

Images cleared_images(const FragmentOutputLayout& layout, const Scene& scene) {
  return Images(layout.color_locations, std::vector<uint32_t>(size_t(scene.width) * scene.height * 4, kClearBits));
}

}  // namespace

FragmentResources make_fragment_resources(ShaderGpu& gpu) {
  FragmentResources res;
  const VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
  res.set_layout = gpu.set_layout({{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages, nullptr},
                                   {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr},
                                   {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr},
                                   {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr},
                                   {4, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, 1, stages, nullptr},
                                   {5, VK_DESCRIPTOR_TYPE_SAMPLER, 1, stages, nullptr},
                                   {6, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 1, stages, nullptr},
                                   {7, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, stages, nullptr},
                                   {8, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages, nullptr},
                                   {9, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages, nullptr}});
  res.set = gpu.descriptor_set(res.set_layout);
  res.push_range = {stages, 0, 32};
  res.push_constants = {0.75f, -0.25f, 0.5f, 1.25f, 0.1f, 0.2f, 0.3f, 0.4f};
  res.dynamic_offset = kDynamicOffset;
  GpuImage texture = mip_texture(gpu);
  VkSampler sampler = gpu.sampler(VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT);
  gpu.write_image(res.set, 0, texture.view, sampler);
  res.storage = gpu.buffer(4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  gpu.write_buffer(res.set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, res.storage);

  std::vector<float> uniforms = uniform_values();
  gpu.write_buffer(res.set, 2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                   gpu.buffer(uniforms.size() * 4, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, uniforms.data()));
  std::vector<uint32_t> table(256);
  for (uint32_t i = 0; i < 256; ++i) table[i] = (i * 2654435761u) >> 20;
  gpu.write_buffer(res.set, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                   gpu.buffer(table.size() * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, table.data()));
  gpu.write_separate(res.set, 4, texture.view, VK_NULL_HANDLE);
  gpu.write_separate(res.set, 5, VK_NULL_HANDLE,
                     gpu.sampler(VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE));
  std::vector<uint8_t> texels(64 * 4);
  for (uint32_t i = 0; i < texels.size(); ++i) texels[i] = uint8_t((i * 167u + 13u) ^ (i >> 3));
  GpuBuffer texel_buffer = gpu.buffer(texels.size(), VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, texels.data());
  gpu.write_texel_buffer(res.set, 6, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,
                         gpu.buffer_view(texel_buffer, VK_FORMAT_R8G8B8A8_UNORM));
  std::vector<float> dynamic(kDynamicOffset / 4 + 64);
  for (uint32_t i = 0; i < dynamic.size(); ++i) dynamic[i] = float(i % 29) * 0.03125f;
  gpu.write_buffer_range(res.set, 7, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC,
                         gpu.buffer(dynamic.size() * 4, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, dynamic.data()), 0, 256);
  GpuImage cube = mip_cube(gpu);
  gpu.write_image(res.set, 8, cube.view, sampler);
  gpu.write_image(res.set, 9, cube.view,
                  gpu.sampler(VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE));
  return res;
}

FragmentResources make_push_descriptor_resources(ShaderGpu& gpu) {
  FragmentResources res;
  const VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
  res.set_layout = gpu.set_layout({{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages, nullptr},
                                   {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr}},
                                  VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR);
  res.push_descriptors = true;
  res.push_range = {stages, 0, 32};
  res.push_constants = {0.75f, -0.25f, 0.5f, 1.25f, 0.1f, 0.2f, 0.3f, 0.4f};
  res.storage = gpu.buffer(16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);  // unused; zeroed per run
  GpuImage texture = mip_texture(gpu);
  VkSampler sampler = gpu.sampler(VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT);
  std::vector<float> uniforms = uniform_values();
  GpuBuffer ubo = gpu.buffer(uniforms.size() * 4, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, uniforms.data());
  res.push_images.push_back({sampler, texture.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
  res.push_buffers.push_back({ubo.buffer, 0, VK_WHOLE_SIZE});
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.descriptorCount = 1;
  w.dstBinding = 0;
  w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  res.push_writes.push_back(w);
  w.dstBinding = 2;
  w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  res.push_writes.push_back(w);
  return res;
}

std::vector<pom::shader::SamplerState> fragment_sampler_states() {
  pom::shader::SamplerState trilinear, nearest_mip;
  trilinear.set = nearest_mip.set = 0;
  trilinear.binding = 0;
  nearest_mip.binding = 5;
  nearest_mip.mip_nearest = true;
  trilinear.max_lod = nearest_mip.max_lod = VK_LOD_CLAMP_NONE;  // ShaderGpu::sampler()
  pom::shader::SamplerState cube_trilinear = trilinear, cube_nearest_mip = nearest_mip;
  cube_trilinear.binding = 8;
  cube_nearest_mip.binding = 9;
  return {trilinear, nearest_mip, cube_trilinear, cube_nearest_mip};
}

Images render_native(ShaderGpu& gpu, const std::vector<uint32_t>& fragment_spirv,
                     const pom::shader::TranslationResult& translation, const Scene& scene, FragmentResources& res,
                     std::vector<uint32_t>* depth) {
  const FragmentOutputLayout& layout = translation.fragment_layout;
  std::vector<uint32_t> vs_spirv;
  std::string log;
  if (!pom::shader::compile_glsl(native_vertex_glsl(translation.interface, scene.point_size), pom::shader::GlslStage::vertex,
                                 0x00010300, &vs_spirv, &log))
    throw std::runtime_error("native vertex shader: " + log);
  VkDevice device = gpu.device();
  VkShaderModule vs = gpu.shader(vs_spirv.data(), vs_spirv.size() * 4);
  VkShaderModule fs = gpu.shader(fragment_spirv.data(), fragment_spirv.size() * 4);
  VkPipelineLayout pipeline_layout = gpu.pipeline_layout({res.set_layout}, {res.push_range});

  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vs;
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fs;
  stages[1].pName = "main";
  VkVertexInputBindingDescription binding{0, kVertexStride, VK_VERTEX_INPUT_RATE_VERTEX};
  std::vector<VkVertexInputAttributeDescription> attributes;
  for (uint32_t l = 0; l <= kReferenceSlots; ++l) attributes.push_back({l, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 16 * l});
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = 1;
  vi.pVertexBindingDescriptions = &binding;
  vi.vertexAttributeDescriptionCount = uint32_t(attributes.size());
  vi.pVertexAttributeDescriptions = attributes.data();
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = scene.point_size > 0.0f ? VK_PRIMITIVE_TOPOLOGY_POINT_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkViewport viewport{0, 0, float(scene.width), float(scene.height), 0, 1};
  VkRect2D area{{0, 0}, {scene.width, scene.height}};
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.pViewports = &viewport;
  vp.scissorCount = 1;
  vp.pScissors = &area;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.cullMode = VK_CULL_MODE_NONE;
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  std::vector<VkFormat> formats;
  std::vector<VkPipelineColorBlendAttachmentState> blends(layout.color_locations);
  for (uint32_t l = 0; l < layout.color_locations; ++l) {
    formats.push_back(target_format(layout.color_kind[l]));
    blends[l].colorWriteMask = 0xf;
  }
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = uint32_t(blends.size());
  cb.pAttachments = blends.data();
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = uint32_t(formats.size());
  rendering.pColorAttachmentFormats = formats.data();
  // Shaders writing gl_FragDepth draw into a D32_SFLOAT target too: test ALWAYS, write on,
  // so that it ends with the last primitive's depth, as the colours do.
  const bool with_depth = layout.writes_depth && depth;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = with_depth;
  ds.depthWriteEnable = with_depth;
  ds.depthCompareOp = VK_COMPARE_OP_ALWAYS;
  if (with_depth) rendering.depthAttachmentFormat = VK_FORMAT_D32_SFLOAT;
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.pDepthStencilState = &ds;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vi;
  info.pInputAssemblyState = &ia;
  info.pViewportState = &vp;
  info.pRasterizationState = &rs;
  info.pMultisampleState = &ms;
  info.pColorBlendState = &cb;
  info.layout = pipeline_layout;
  VkPipeline pipeline;
  SHADER_TEST_VK(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  gpu.defer([device, pipeline] { vkDestroyPipeline(device, pipeline, nullptr); });

  std::vector<float> vertices = vertex_data(scene);
  GpuBuffer vb = gpu.buffer(vertices.size() * 4, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices.data());
  std::vector<GpuImage> targets;
  for (VkFormat format : formats) targets.push_back(gpu.color_target(format, scene.width, scene.height));
  GpuImage depth_image;
  if (with_depth) depth_image = gpu.depth_target(scene.width, scene.height);
  std::memset(res.storage.mapped, 0, size_t(res.storage.size));
  gpu.run([&](VkCommandBuffer cmd) {
    std::vector<VkRenderingAttachmentInfo> attachments;
    for (const GpuImage& target : targets) {
      ShaderGpu::transition(cmd, target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
      VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
      a.imageView = target.view;
      a.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      for (int c = 0; c < 4; ++c) a.clearValue.color.uint32[c] = kClearBits;
      attachments.push_back(a);
    }
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = area;
    ri.layerCount = 1;
    ri.colorAttachmentCount = uint32_t(attachments.size());
    ri.pColorAttachments = attachments.data();
    VkRenderingAttachmentInfo depth_attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    if (with_depth) {
      ShaderGpu::transition_depth(cmd, depth_image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
      depth_attachment.imageView = depth_image.view;
      depth_attachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
      depth_attachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      depth_attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      depth_attachment.clearValue.depthStencil.depth = 1.0f;
      ri.pDepthAttachment = &depth_attachment;
    }
    vkCmdBeginRendering(cmd, &ri);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    bind_app_set(gpu, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout, res);
    vkCmdPushConstants(cmd, pipeline_layout, res.push_range.stageFlags, 0, res.push_range.size,
                       res.push_constants.data());
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb.buffer, &offset);
    vkCmdDraw(cmd, uint32_t(scene.vertices.size()), 1, 0, 0);
    vkCmdEndRendering(cmd);
  });
  Images images;
  for (const GpuImage& target : targets) images.push_back(gpu.read_image(target));
  if (with_depth) *depth = gpu.read_depth(depth_image);
  return images;
}

Images render_translated(ShaderGpu& gpu, const pom::shader::TranslationResult& translation, const Scene& scene,
                         FragmentResources& res, std::vector<uint32_t>* depth,
                         const std::vector<VkImageView>& input_attachments) {
  const FragmentOutputLayout& layout = translation.fragment_layout;
  RasterWork work = rasterize_reference(scene, layout);
  const uint32_t quad_count = work.quad_count();
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  // The wrapper writes each quad's shaded record (records/fragment_records.h) with a
  // colour block per location into the entry its quad names; here quad q's is record q
  // of the output buffer.
  const uint32_t record_words = pom::records::pom_shaded_quad_words(layout.color_locations);
  GpuBuffer params = gpu.buffer(16, usage, std::vector<uint32_t>{quad_count, 0, layout.color_locations, 0}.data());
  std::vector<uint32_t> wrapper_quads(size_t(quad_count) * 4 + 4, 0u);  // never empty
  for (uint32_t q = 0; q < quad_count; ++q) {
    const uint32_t* in = &work.quads[4 * size_t(q)];  // x, y, primitive, coverage
    uint32_t* out = &wrapper_quads[4 * size_t(q)];
    out[pom::records::kWrapperQuadPosition] = in[0] | (in[1] << 16);
    out[pom::records::kWrapperQuadSequence] = in[2];
    out[pom::records::kWrapperQuadFlags] = in[3];
    out[pom::records::kWrapperQuadEntry] = 1u + q * record_words;
  }
  work.primitives.resize(work.primitives.size() + 4, 0u);
  GpuBuffer quads = gpu.buffer(wrapper_quads.size() * 4, usage, wrapper_quads.data());
  GpuBuffer primitives = gpu.buffer(work.primitives.size() * 4, usage, work.primitives.data());
  const size_t out_words = size_t(quad_count) * record_words + 4;
  GpuBuffer output = gpu.buffer(out_words * 4, usage);

  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  std::vector<VkDescriptorSetLayoutBinding> layer_bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr},
                                                              {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr},
                                                              {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr},
                                                              {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr}};
  for (uint32_t k = 0; k < input_attachments.size(); ++k)
    layer_bindings.push_back(
        {pom::shader::kFragmentInputAttachmentBinding + k, VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE, 1, compute, nullptr});
  VkDescriptorSetLayout layer_layout = gpu.set_layout(layer_bindings);
  VkDescriptorSet layer_set = gpu.descriptor_set(layer_layout);
  for (uint32_t k = 0; k < input_attachments.size(); ++k)
    gpu.write_separate(layer_set, pom::shader::kFragmentInputAttachmentBinding + k, input_attachments[k],
                       VK_NULL_HANDLE);
  gpu.write_buffer(layer_set, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, params);
  gpu.write_buffer(layer_set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, quads);
  gpu.write_buffer(layer_set, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, primitives);
  gpu.write_buffer(layer_set, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, output);
  VkPipelineLayout pipeline_layout = gpu.pipeline_layout({res.set_layout, layer_layout}, {res.push_range});
  VkPipeline pipeline = gpu.compute_pipeline(translation.spirv, pipeline_layout);
  std::memset(res.storage.mapped, 0, size_t(res.storage.size));
  gpu.run([&](VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    bind_app_set(gpu, cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout, res);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout, 1, 1, &layer_set, 0, nullptr);
    vkCmdPushConstants(cmd, pipeline_layout, res.push_range.stageFlags, 0, res.push_range.size,
                       res.push_constants.data());
    const uint32_t groups = (quad_count * 4 + pom::shader::kFragmentWrapperLocalSize - 1) /
                            pom::shader::kFragmentWrapperLocalSize;
    if (groups) vkCmdDispatch(cmd, groups, 1, 1);
  });

  // Compose in primitive order, as the native draw does without depth test or blending.
  // With one sample per pixel, a written sample mask without bit 0 drops the fragment;
  // depth (when written) is the shader's value (the scenes keep it inside [0, 1], where
  // the viewport clamp does nothing).
  Images images = cleared_images(layout, scene);
  const bool with_depth = layout.writes_depth && depth;
  if (with_depth) depth->assign(size_t(scene.width) * scene.height, 0x3f800000u);
  const uint32_t* words = static_cast<const uint32_t*>(output.mapped);
  for (uint32_t q = 0; q < quad_count; ++q) {
    const uint32_t* record = words + size_t(q) * record_words;
    // Coverage: covered, not discarded, sample mask bit 0 (one sample).
    const uint32_t coverage = pom::records::pom_quad_coverage(record[pom::records::kShadedWordHeader]);
    for (uint32_t lane = 0; lane < 4; ++lane) {
      if (!(coverage & (1u << lane))) continue;
      const uint32_t x = work.quads[4 * q] + (lane & 1), y = work.quads[4 * q + 1] + (lane >> 1);
      if (with_depth) (*depth)[size_t(y) * scene.width + x] = record[pom::records::kShadedWordDepth + lane];
      for (uint32_t l = 0; l < layout.color_locations; ++l)
        std::memcpy(&images[l][(size_t(y) * scene.width + x) * 4],
                    record + pom::records::kShadedWordColor + pom::records::kShadedColorWords * l + 4 * lane, 16);
    }
  }
  return images;
}

std::string compare_images(const Images& native, const Images& translated, uint32_t width) {
  std::ostringstream report;
  if (native.size() != translated.size()) return "different numbers of colour locations";
  for (size_t l = 0; l < native.size(); ++l) {
    uint32_t differing = 0;
    for (size_t p = 0; p < native[l].size() / 4; ++p) {
      if (std::memcmp(&native[l][4 * p], &translated[l][4 * p], 16) == 0) continue;
      if (differing++ < 6) {
        report << "location " << l << " pixel (" << p % width << ", " << p / width << "): native " << std::hex;
        for (int c = 0; c < 4; ++c) report << native[l][4 * p + c] << ' ';
        report << "translated ";
        for (int c = 0; c < 4; ++c) report << translated[l][4 * p + c] << ' ';
        report << std::dec << "\n";
      }
    }
    if (differing) report << "location " << l << ": " << differing << " differing pixels\n";
  }
  return report.str();
}

uint32_t written_pixels(const std::vector<uint32_t>& image) {
  uint32_t n = 0;
  for (size_t p = 0; p < image.size() / 4; ++p)
    if (image[4 * p] != kClearBits || image[4 * p + 1] != kClearBits) ++n;
  return n;
}

}  // namespace pom::shader_test
