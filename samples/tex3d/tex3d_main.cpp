// pom_sample_tex3d: the paper's Tex3D benchmark scene (section 5, Table 1), scaled down.
// A 3D-texture volume renderer: view-aligned slices through a procedural RGBA8 volume,
// drawn back to front (one draw of two triangles per slice), each fragment one trilinear
// sample (sampler3D, LINEAR filtering, one mip level, transparent-black border) blended
// with SRC_ALPHA / ONE_MINUS_SRC_ALPHA. Few, huge triangles: the scene is fill-bound.
#include "descriptor_set.h"
#include "fragment_counter.h"
#include "gpu_buffer.h"
#include "gpu_image.h"
#include "graphics_pipeline.h"
#include "math.h"
#include "offscreen_target.h"
#include "sample_runner.h"
#include "vk_check.h"
#include "volume_texture.h"
#include "vulkan_context.h"

#include "tex3d.frag.h"
#include "tex3d.vert.h"

#include <cmath>
#include <memory>

namespace pom::samples::tex3d {
namespace {

struct Settings {
  uint32_t volume = 64;   // texels per volume edge (the paper: 256)
  uint32_t slices = 64;  // the paper: 256 (512 triangles)
  float angle = 30.0f;    // camera azimuth, degrees
};

struct SliceVertex {
  glm::vec3 position;
  glm::vec3 texcoord;
};

struct FrameUniforms {
  glm::mat4 view_proj;
  glm::vec4 params;
};

VkSampler create_volume_sampler(VkDevice device) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = VK_FILTER_LINEAR;
  info.minFilter = VK_FILTER_LINEAR;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
  info.minLod = 0.0f;
  info.maxLod = 0.0f;
  VkSampler sampler = VK_NULL_HANDLE;
  SAMPLE_CHECK_VK(vkCreateSampler(device, &info, nullptr, &sampler));
  return sampler;
}

class Tex3DScene : public Scene {
 public:
  Tex3DScene(const VulkanContext& context, const OffscreenTarget& target, const Settings& s)
      : device_(context.device()), slices_(s.slices) {
    const glm::vec3 eye(3.5f * std::sin(glm::radians(s.angle)), 1.2f, 3.5f * std::cos(glm::radians(s.angle)));
    const glm::mat4 view = glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    FrameUniforms uniforms{};
    uniforms.view_proj = vulkan_perspective(glm::radians(45.0f), float(target.width()) / float(target.height()), 0.1f, 20.0f) * view;
    uniforms.params = glm::vec4(16.0f / float(s.slices), 0, 0, 0);

    // Slices perpendicular to the view direction through the volume's bounding sphere,
    // farthest first; texture coordinates map [-1, 1]^3 onto [0, 1]^3.
    const glm::vec3 forward = glm::normalize(-eye);
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, forward);
    const float radius = std::sqrt(3.0f);
    std::vector<SliceVertex> vertices;
    FragmentCounter counter(target.width(), target.height());
    for (uint32_t k = 0; k < s.slices; ++k) {
      const float t = radius * (1.0f - 2.0f * (float(k) + 0.5f) / float(s.slices));
      const glm::vec3 centre = forward * t;
      const glm::vec3 corner[4] = {centre - radius * right - radius * up, centre + radius * right - radius * up,
                                   centre + radius * right + radius * up, centre - radius * right + radius * up};
      for (int i : {0, 1, 2, 0, 2, 3}) vertices.push_back(SliceVertex{corner[i], corner[i] * 0.5f + 0.5f});
      const size_t b = vertices.size() - 6;
      for (size_t i = b; i < b + 6; i += 3)
        counter.add_triangle(uniforms.view_proj * glm::vec4(vertices[i].position, 1.0f),
                             uniforms.view_proj * glm::vec4(vertices[i + 1].position, 1.0f),
                             uniforms.view_proj * glm::vec4(vertices[i + 2].position, 1.0f));
    }
    figures_.scene = "Tex3D";
    figures_.input = std::to_string(s.volume) + "^3 volume, " + std::to_string(s.slices) + " slices";
    figures_.triangles = counter.triangles();
    figures_.fragments = counter.fragments();
    figures_.clipped_triangles = counter.clipped_triangles();

    ImageDescription texture;
    texture.type = VK_IMAGE_TYPE_3D;
    texture.format = VK_FORMAT_R8G8B8A8_UNORM;
    texture.extent = {s.volume, s.volume, s.volume};
    texture.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    volume_ = std::make_unique<GpuImage>(context, texture);
    volume_->upload(context, make_volume_texels(s.volume));
    sampler_ = create_volume_sampler(device_);

    vertex_buffer_ = GpuBuffer(context, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
    uniform_buffer_ = GpuBuffer(context, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, sizeof uniforms, &uniforms);
    descriptors_ = std::make_unique<DescriptorSet>(
        device_, std::vector<DescriptorBinding>{
                     {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
                     {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}});
    descriptors_->write_uniform_buffer(0, uniform_buffer_.buffer(), sizeof uniforms);
    descriptors_->write_image_sampler(1, volume_->view(), sampler_);
    layout_ = create_pipeline_layout(device_, {descriptors_->layout()});
    GraphicsPipelineDescription d;
    d.vertex = shader_code(tex3d_vert_spv);
    d.fragment = shader_code(tex3d_frag_spv);
    d.vertex_stride = sizeof(SliceVertex);
    d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(SliceVertex, position)},
                    {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(SliceVertex, texcoord)}};
    d.blending = Blending::Alpha;
    d.layout = layout_;
    d.render_pass = target.render_pass();
    pipeline_ = create_graphics_pipeline(device_, d);
  }

  ~Tex3DScene() override {
    vkDestroyPipeline(device_, pipeline_, nullptr);
    vkDestroyPipelineLayout(device_, layout_, nullptr);
    vkDestroySampler(device_, sampler_, nullptr);
  }

  SceneFigures figures() const override { return figures_; }
  std::array<float, 4> clear_color() const override { return {0.0f, 0.0f, 0.0f, 1.0f}; }

  void record(VkCommandBuffer cmd, bool) const override {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    const VkDescriptorSet set = descriptors_->set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
    const VkBuffer buffer = vertex_buffer_.buffer();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
    for (uint32_t k = 0; k < slices_; ++k) vkCmdDraw(cmd, 6, 1, 6 * k, 0);
  }

 private:
  VkDevice device_;
  uint32_t slices_;
  SceneFigures figures_;
  std::unique_ptr<GpuImage> volume_;
  VkSampler sampler_ = VK_NULL_HANDLE;
  GpuBuffer vertex_buffer_, uniform_buffer_;
  std::unique_ptr<DescriptorSet> descriptors_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

}  // namespace
}  // namespace pom::samples::tex3d

int main(int argc, char** argv) {
  using namespace pom::samples;
  tex3d::Settings settings;
  OptionParser parser("pom_sample_tex3d",
                      "3D-texture volume rendering: back-to-front view-aligned slices through a procedural volume, "
                      "sampled trilinearly and alpha-blended (the paper's Tex3D scene).");
  parser.add("volume", &settings.volume, 2, 512, "texels per volume edge (the paper: 256)");
  parser.add("slices", &settings.slices, 1, 4096, "view-aligned slices (2 triangles each; the paper: 256)");
  parser.add("angle", &settings.angle, -360.0f, 360.0f, "camera azimuth in degrees");
  return run_sample(argc, argv, parser, [&](const VulkanContext& context, const OffscreenTarget& target, const CommonOptions&) {
    return std::make_unique<tex3d::Tex3DScene>(context, target, settings);
  });
}
