// Input attachments against a native two-subpass render pass: subpass 0 draws a scene into
// attachment 0, subpass 1 draws it again with fs_input_attachment.frag, which reads
// attachment 0 at its pixel (subpassLoad) and writes attachment 1. The translated shader
// runs on the same scene's quads and fetches the natively written attachment 0 from the
// layer's binding 4 (fragment_wrapper.h); its image must equal attachment 1 bit for bit,
// with both quad-operation paths.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

#include "fragment_compare.h"
#include "fs_input_attachment.frag.h"

namespace pom::shader_test {
namespace {

using pom::shader::QuadOperations;

constexpr uint32_t kStride = 16 * (1 + kReferenceSlots);
constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

std::vector<uint32_t> compile(const std::string& glsl, pom::shader::GlslStage stage) {
  std::vector<uint32_t> spirv;
  std::string log;
  if (!pom::shader::compile_glsl(glsl, stage, 0x00010300, &spirv, &log)) throw std::runtime_error(log);
  return spirv;
}

// Subpass 0: a colour from the scene's first varying slot (not a constant, so that every
// pixel reads something of its own).
const char* kFirstVertex =
    "#version 450\nlayout(location = 0) in vec4 p;\nlayout(location = 1) in vec4 s0;\n"
    "layout(location = 0) out vec4 v;\nvoid main() { gl_Position = p; v = s0; }\n";
const char* kFirstFragment =
    "#version 450\nlayout(location = 0) in vec4 v;\nlayout(location = 0) out vec4 c;\n"
    "void main() { c = v * vec4(1.5, -2.0, 0.75, 3.0) + vec4(0.5); }\n";
const char* kSecondVertex =
    "#version 450\nlayout(location = 0) in vec4 p;\nvoid main() { gl_Position = p; }\n";

VkPipeline graphics_pipeline(ShaderGpu& gpu, VkRenderPass pass, uint32_t subpass, VkPipelineLayout layout,
                             const std::vector<uint32_t>& vs, const std::vector<uint32_t>& fs, const Scene& scene) {
  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = gpu.shader(vs.data(), vs.size() * 4);
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = gpu.shader(fs.data(), fs.size() * 4);
  stages[1].pName = "main";
  VkVertexInputBindingDescription binding{0, kStride, VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription attributes[2] = {{0, 0, kFormat, 0}, {1, 0, kFormat, 16}};
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = 1;
  vi.pVertexBindingDescriptions = &binding;
  vi.vertexAttributeDescriptionCount = 2;
  vi.pVertexAttributeDescriptions = attributes;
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
  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask = 0xf;
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = 1;
  cb.pAttachments = &blend;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vi;
  info.pInputAssemblyState = &ia;
  info.pViewportState = &vp;
  info.pRasterizationState = &rs;
  info.pMultisampleState = &ms;
  info.pDepthStencilState = &ds;
  info.pColorBlendState = &cb;
  info.layout = layout;
  info.renderPass = pass;
  info.subpass = subpass;
  VkPipeline pipeline;
  SHADER_TEST_VK(vkCreateGraphicsPipelines(gpu.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
  VkDevice device = gpu.device();
  gpu.defer([device, pipeline] { vkDestroyPipeline(device, pipeline, nullptr); });
  return pipeline;
}

class InputAttachment : public ::testing::TestWithParam<QuadOperations> {
 protected:
  static ShaderGpu& gpu() {
    static ShaderGpu instance;
    return instance;
  }
};

TEST_P(InputAttachment, MatchesNativeSubpass) {
  if (GetParam() == QuadOperations::subgroup && !gpu().quad_ops_in_compute())
    GTEST_SKIP() << "device has no quad operations in compute";
  const std::vector<uint32_t> spirv(fs_input_attachment_frag_spv,
                                    fs_input_attachment_frag_spv + sizeof(fs_input_attachment_frag_spv) / 4);
  pom::shader::ShaderTranslator translator;
  pom::shader::FragmentRequest request;
  request.source.code = spirv.data();
  request.source.size_bytes = spirv.size() * 4;
  request.options.layer_set = 1;
  request.options.quad_operations = GetParam();
  pom::shader::TranslationResult r = translator.translate_fragment(request);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(pom::shader::validate_spirv(r.spirv), "");
  ASSERT_EQ(r.fragment_layout.input_attachments, 1u);

  ShaderGpu& g = gpu();
  VkDevice device = g.device();
  Scene scene = make_scene(13, -1.0f, 2.0f);
  GpuImage previous = g.color_target(kFormat, scene.width, scene.height,
                                     VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
  GpuImage target = g.color_target(kFormat, scene.width, scene.height);

  // Attachment 0: written by subpass 0, read by subpass 1, then sampled by the translated
  // dispatch; attachment 1: subpass 1's output, read back.
  VkAttachmentDescription attachments[2] = {};
  for (VkAttachmentDescription& a : attachments) {
    a.format = kFormat;
    a.samples = VK_SAMPLE_COUNT_1_BIT;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  }
  attachments[0].finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  attachments[1].finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkAttachmentReference first_color{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference second_input{0, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkAttachmentReference second_color{1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpasses[2] = {};
  subpasses[0].pipelineBindPoint = subpasses[1].pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpasses[0].colorAttachmentCount = 1;
  subpasses[0].pColorAttachments = &first_color;
  subpasses[1].inputAttachmentCount = 1;
  subpasses[1].pInputAttachments = &second_input;
  subpasses[1].colorAttachmentCount = 1;
  subpasses[1].pColorAttachments = &second_color;
  VkSubpassDependency dependencies[2] = {};
  dependencies[0] = {0,
                     1,
                     VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                     VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_ACCESS_INPUT_ATTACHMENT_READ_BIT,
                     VK_DEPENDENCY_BY_REGION_BIT};
  dependencies[1] = {1,
                     VK_SUBPASS_EXTERNAL,
                     VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                     VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                     VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                     VK_ACCESS_MEMORY_READ_BIT,
                     0};
  VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rp.attachmentCount = 2;
  rp.pAttachments = attachments;
  rp.subpassCount = 2;
  rp.pSubpasses = subpasses;
  rp.dependencyCount = 2;
  rp.pDependencies = dependencies;
  VkRenderPass pass;
  SHADER_TEST_VK(vkCreateRenderPass(device, &rp, nullptr, &pass));
  g.defer([device, pass] { vkDestroyRenderPass(device, pass, nullptr); });
  VkImageView views[2] = {previous.view, target.view};
  VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb.renderPass = pass;
  fb.attachmentCount = 2;
  fb.pAttachments = views;
  fb.width = scene.width;
  fb.height = scene.height;
  fb.layers = 1;
  VkFramebuffer framebuffer;
  SHADER_TEST_VK(vkCreateFramebuffer(device, &fb, nullptr, &framebuffer));
  g.defer([device, framebuffer] { vkDestroyFramebuffer(device, framebuffer, nullptr); });

  VkDescriptorSetLayout input_layout =
      g.set_layout({{0, VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
  VkDescriptorSet input_set = g.descriptor_set(input_layout);
  g.write_input_attachment(input_set, 0, previous.view);
  VkPipelineLayout first_layout = g.pipeline_layout({});
  VkPipelineLayout second_layout = g.pipeline_layout({input_layout});
  VkPipeline first = graphics_pipeline(g, pass, 0, first_layout, compile(kFirstVertex, pom::shader::GlslStage::vertex),
                                       compile(kFirstFragment, pom::shader::GlslStage::fragment), scene);
  VkPipeline second =
      graphics_pipeline(g, pass, 1, second_layout, compile(kSecondVertex, pom::shader::GlslStage::vertex), spirv, scene);

  std::vector<float> vertices;
  for (const SceneVertex& v : scene.vertices) {
    vertices.insert(vertices.end(), v.clip, v.clip + 4);
    for (uint32_t s = 0; s < kReferenceSlots; ++s)
      for (uint32_t c = 0; c < 4; ++c) {
        float f;
        std::memcpy(&f, &v.slots[s][c], 4);
        vertices.push_back(f);
      }
  }
  GpuBuffer vb = g.buffer(vertices.size() * 4, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices.data());
  g.run([&](VkCommandBuffer cmd) {
    VkClearValue clears[2];
    for (VkClearValue& c : clears)
      for (int i = 0; i < 4; ++i) c.color.uint32[i] = kClearBits;
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = pass;
    begin.framebuffer = framebuffer;
    begin.renderArea = {{0, 0}, {scene.width, scene.height}};
    begin.clearValueCount = 2;
    begin.pClearValues = clears;
    VkDeviceSize offset = 0;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb.buffer, &offset);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, first);
    vkCmdDraw(cmd, uint32_t(scene.vertices.size()), 1, 0, 0);
    vkCmdNextSubpass(cmd, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, second);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, second_layout, 0, 1, &input_set, 0, nullptr);
    vkCmdDraw(cmd, uint32_t(scene.vertices.size()), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  Images native = {g.read_image(target)};

  // The app's set 0 is unused by the translation (the input attachment moved to the
  // layer's set); any compatible set layout does for set 0.
  FragmentResources res = make_fragment_resources(g);
  Images translated = render_translated(g, r, scene, res, nullptr, {previous.view});
  EXPECT_GT(written_pixels(native[0]), 500u);
  EXPECT_EQ(compare_images(native, translated, scene.width), "");
}

INSTANTIATE_TEST_SUITE_P(QuadPaths, InputAttachment,
                         ::testing::Values(QuadOperations::subgroup, QuadOperations::shared_memory),
                         [](const ::testing::TestParamInfo<QuadOperations>& p) {
                           return std::string(p.param == QuadOperations::subgroup ? "Subgroup" : "SharedMemory");
                         });

}  // namespace
}  // namespace pom::shader_test
