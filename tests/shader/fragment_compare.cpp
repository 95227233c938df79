// Native and translated fragment runs and their image comparison (see fragment_compare.h).
#include "fragment_compare.h"

#include <cstring>
#include <sstream>
#include <stdexcept>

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
std::string native_vertex_glsl(const pom::shader::ShaderInterface& iface) {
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
                                   {7, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, stages, nullptr}});
  res.set = gpu.descriptor_set(res.set_layout);
  res.push_range = {stages, 0, 32};
  res.push_constants = {0.75f, -0.25f, 0.5f, 1.25f, 0.1f, 0.2f, 0.3f, 0.4f};
  res.dynamic_offset = kDynamicOffset;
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
  GpuImage texture = gpu.texture(VK_FORMAT_R8G8B8A8_UNORM, 256, 256, levels);
  VkSampler sampler = gpu.sampler(VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT);
  gpu.write_image(res.set, 0, texture.view, sampler);
  res.storage = gpu.buffer(4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  gpu.write_buffer(res.set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, res.storage);

  std::vector<float> uniforms(64);
  for (uint32_t i = 0; i < 64; ++i) uniforms[i] = float((i * 37) % 17) / 16.0f - 0.5f;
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
  return res;
}

Images render_native(ShaderGpu& gpu, const std::vector<uint32_t>& fragment_spirv,
                     const pom::shader::TranslationResult& translation, const Scene& scene, FragmentResources& res) {
  const FragmentOutputLayout& layout = translation.fragment_layout;
  std::vector<uint32_t> vs_spirv;
  std::string log;
  if (!pom::shader::compile_glsl(native_vertex_glsl(translation.interface), pom::shader::GlslStage::vertex,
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
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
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
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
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
    vkCmdBeginRendering(cmd, &ri);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout, 0, 1, &res.set, 1,
                            &res.dynamic_offset);
    vkCmdPushConstants(cmd, pipeline_layout, res.push_range.stageFlags, 0, res.push_range.size,
                       res.push_constants.data());
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb.buffer, &offset);
    vkCmdDraw(cmd, uint32_t(scene.vertices.size()), 1, 0, 0);
    vkCmdEndRendering(cmd);
  });
  Images images;
  for (const GpuImage& target : targets) images.push_back(gpu.read_image(target));
  return images;
}

Images render_translated(ShaderGpu& gpu, const pom::shader::TranslationResult& translation, const Scene& scene,
                         FragmentResources& res) {
  const FragmentOutputLayout& layout = translation.fragment_layout;
  RasterWork work = rasterize_reference(scene, layout);
  const uint32_t quad_count = work.quad_count();
  const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  GpuBuffer params = gpu.buffer(16, usage, std::vector<uint32_t>{quad_count, 0, 0, 0}.data());
  work.quads.resize(work.quads.size() + 4, 0u);  // never empty
  work.primitives.resize(work.primitives.size() + 4, 0u);
  GpuBuffer quads = gpu.buffer(work.quads.size() * 4, usage, work.quads.data());
  GpuBuffer primitives = gpu.buffer(work.primitives.size() * 4, usage, work.primitives.data());
  const size_t out_words = size_t(quad_count) * 4 * layout.pixel_words + 4;
  GpuBuffer output = gpu.buffer(out_words * 4, usage);

  const VkShaderStageFlags compute = VK_SHADER_STAGE_COMPUTE_BIT;
  VkDescriptorSetLayout layer_layout = gpu.set_layout({{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr},
                                                       {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr},
                                                       {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr},
                                                       {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, compute, nullptr}});
  VkDescriptorSet layer_set = gpu.descriptor_set(layer_layout);
  gpu.write_buffer(layer_set, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, params);
  gpu.write_buffer(layer_set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, quads);
  gpu.write_buffer(layer_set, 2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, primitives);
  gpu.write_buffer(layer_set, 3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, output);
  VkPipelineLayout pipeline_layout = gpu.pipeline_layout({res.set_layout, layer_layout}, {res.push_range});
  VkPipeline pipeline = gpu.compute_pipeline(translation.spirv, pipeline_layout);
  std::memset(res.storage.mapped, 0, size_t(res.storage.size));
  gpu.run([&](VkCommandBuffer cmd) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
    VkDescriptorSet sets[2] = {res.set, layer_set};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_layout, 0, 2, sets, 1, &res.dynamic_offset);
    vkCmdPushConstants(cmd, pipeline_layout, res.push_range.stageFlags, 0, res.push_range.size,
                       res.push_constants.data());
    const uint32_t groups = (quad_count * 4 + pom::shader::kFragmentWrapperLocalSize - 1) /
                            pom::shader::kFragmentWrapperLocalSize;
    if (groups) vkCmdDispatch(cmd, groups, 1, 1);
  });

  // Compose in primitive order, as the native draw does without depth test or blending.
  Images images = cleared_images(layout, scene);
  const uint32_t* words = static_cast<const uint32_t*>(output.mapped);
  for (uint32_t q = 0; q < quad_count; ++q) {
    for (uint32_t lane = 0; lane < 4; ++lane) {
      const uint32_t* pixel = words + (size_t(q) * 4 + lane) * layout.pixel_words;
      if (!(pixel[layout.status_word] & 1u)) continue;
      const uint32_t x = work.quads[4 * q] + (lane & 1), y = work.quads[4 * q + 1] + (lane >> 1);
      for (uint32_t l = 0; l < layout.color_locations; ++l)
        std::memcpy(&images[l][(size_t(y) * scene.width + x) * 4], pixel + 4 * l, 16);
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
