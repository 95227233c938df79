// pom_sample_nurbs: the paper's Nurbs benchmark scene (section 5, Table 1), scaled down.
// The patches of a rational bicubic B-spline surface are tessellated on the CPU and drawn
// in several passes, every patch in order (one indexed draw each), opaque, with a
// D32_SFLOAT depth test (LESS_OR_EQUAL). Each pass draws the whole surface turned a
// little further about the vertical axis, so the passes interpenetrate and the depth test
// decides every pixel; like the paper's multipass rendering, each pass repeats the work.
#include "descriptor_set.h"
#include "fragment_counter.h"
#include "gpu_buffer.h"
#include "graphics_pipeline.h"
#include "math.h"
#include "nurbs_surface.h"
#include "offscreen_target.h"
#include "sample_runner.h"
#include "vk_check.h"
#include "vulkan_context.h"

#include "nurbs.frag.h"
#include "nurbs.vert.h"

#include <cmath>
#include <memory>

namespace pom::samples::nurbs {
namespace {

struct Settings {
  uint32_t ring = 16;  // control points (and patches) around the ring
  uint32_t tube = 8;   // ... around the tube
  uint32_t tess = 8;   // quads per patch edge (the paper: 512 triangles per patch, i.e. 16)
  uint32_t passes = 4; // the paper: 8
};

struct FrameUniforms {
  glm::mat4 view_proj;
  glm::vec4 light_dir;
};

struct PassConstants {
  glm::mat4 model;
  glm::vec4 color;
};

class NurbsScene : public Scene {
 public:
  NurbsScene(const VulkanContext& context, const OffscreenTarget& target, const Settings& s)
      : device_(context.device()), settings_(s) {
    const NurbsSurface surface(s.ring, s.tube);
    std::vector<PatchVertex> vertices;
    for (uint32_t p = 0; p < surface.patch_count(); ++p) surface.tessellate(p, s.tess, &vertices);
    const std::vector<uint16_t> indices = grid_indices(s.tess);
    patches_ = surface.patch_count();
    index_count_ = uint32_t(indices.size());

    FrameUniforms uniforms{};
    const glm::mat4 view = glm::lookAt(glm::vec3(0.0f, 1.2f, 3.6f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    uniforms.view_proj = vulkan_perspective(glm::radians(45.0f), float(target.width()) / float(target.height()), 0.1f, 20.0f) * view;
    uniforms.light_dir = glm::vec4(glm::normalize(glm::vec3(-0.3f, 0.8f, 0.6f)), 0.0f);

    FragmentCounter counter(target.width(), target.height());
    const uint32_t per_patch = (s.tess + 1) * (s.tess + 1);
    for (uint32_t pass = 0; pass < s.passes; ++pass) {
      PassConstants c{};
      const float turn = 3.14159265f * float(pass) / float(s.passes);
      // Stand the ring upright (about x), then turn it about the vertical axis.
      c.model = glm::rotate(glm::mat4(1.0f), turn, glm::vec3(0, 1, 0)) *
                glm::rotate(glm::mat4(1.0f), 1.5707963f, glm::vec3(1, 0, 0));
      const float hue = float(pass) / float(s.passes);
      c.color = glm::vec4(0.55f + 0.45f * std::cos(6.2831853f * hue), 0.55f + 0.45f * std::cos(6.2831853f * (hue - 0.33f)),
                          0.55f + 0.45f * std::cos(6.2831853f * (hue - 0.67f)), 1.0f);
      passes_.push_back(c);
      for (uint32_t p = 0; p < patches_; ++p)
        for (size_t i = 0; i + 2 < indices.size(); i += 3) {
          const PatchVertex* v = &vertices[size_t(p) * per_patch];
          counter.add_triangle(uniforms.view_proj * (c.model * glm::vec4(v[indices[i]].position, 1.0f)),
                               uniforms.view_proj * (c.model * glm::vec4(v[indices[i + 1]].position, 1.0f)),
                               uniforms.view_proj * (c.model * glm::vec4(v[indices[i + 2]].position, 1.0f)));
        }
    }
    figures_.scene = "Nurbs";
    figures_.input = std::to_string(patches_) + " patches, " + std::to_string(s.passes) + " passes, " +
                     std::to_string(2 * s.tess * s.tess) + " triangles per patch";
    figures_.triangles = counter.triangles();
    figures_.fragments = counter.fragments();
    figures_.clipped_triangles = counter.clipped_triangles();

    vertex_buffer_ = GpuBuffer(context, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
    index_buffer_ = GpuBuffer(context, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, indices);
    uniform_buffer_ = GpuBuffer(context, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, sizeof uniforms, &uniforms);
    descriptors_ = std::make_unique<DescriptorSet>(
        device_, std::vector<DescriptorBinding>{
                     {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT}});
    descriptors_->write_uniform_buffer(0, uniform_buffer_.buffer(), sizeof uniforms);
    layout_ = create_pipeline_layout(device_, {descriptors_->layout()}, VK_SHADER_STAGE_VERTEX_BIT, sizeof(PassConstants));
    GraphicsPipelineDescription d;
    d.vertex = shader_code(nurbs_vert_spv);
    d.fragment = shader_code(nurbs_frag_spv);
    d.vertex_stride = sizeof(PatchVertex);
    d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(PatchVertex, position)},
                    {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(PatchVertex, normal)},
                    {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(PatchVertex, uv)}};
    d.layout = layout_;
    d.render_pass = target.render_pass();
    d.depth_test = true;
    d.depth_write = true;
    d.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
    pipeline_ = create_graphics_pipeline(device_, d);
    d.depth_test = false;  // the occlusion-query count sees every rasterized fragment
    d.depth_write = false;
    counting_pipeline_ = create_graphics_pipeline(device_, d);
  }

  ~NurbsScene() override {
    vkDestroyPipeline(device_, counting_pipeline_, nullptr);
    vkDestroyPipeline(device_, pipeline_, nullptr);
    vkDestroyPipelineLayout(device_, layout_, nullptr);
  }

  SceneFigures figures() const override { return figures_; }
  std::array<float, 4> clear_color() const override { return {0.1f, 0.1f, 0.12f, 1.0f}; }

  void record(VkCommandBuffer cmd, bool counting) const override {
    bind(cmd, counting);
    const int32_t per_patch = int32_t((settings_.tess + 1) * (settings_.tess + 1));
    for (const PassConstants& pass : passes_) {
      vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof pass, &pass);
      for (uint32_t p = 0; p < patches_; ++p) vkCmdDrawIndexed(cmd, index_count_, 1, 0, int32_t(p) * per_patch, 0);
    }
  }

  // --contexts: one item per patch and pass, in the serial order (pass by pass, patch by
  // patch). As in the paper, each patch is preceded by a semaphore P and followed by a
  // semaphore V (sample_runner.h): a total order, the serial one.
  size_t parallel_items() const override { return size_t(patches_) * passes_.size(); }

  void record_context_state(VkCommandBuffer cmd) const override { bind(cmd, false); }

  void record_item(VkCommandBuffer cmd, size_t item) const override {
    const PassConstants& pass = passes_[item / patches_];
    const uint32_t p = uint32_t(item % patches_);
    const int32_t per_patch = int32_t((settings_.tess + 1) * (settings_.tess + 1));
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof pass, &pass);
    vkCmdDrawIndexed(cmd, index_count_, 1, 0, int32_t(p) * per_patch, 0);
  }

 private:
  void bind(VkCommandBuffer cmd, bool counting) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, counting ? counting_pipeline_ : pipeline_);
    const VkDescriptorSet set = descriptors_->set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
    const VkBuffer buffer = vertex_buffer_.buffer();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
    vkCmdBindIndexBuffer(cmd, index_buffer_.buffer(), 0, VK_INDEX_TYPE_UINT16);
  }

  VkDevice device_;
  Settings settings_;
  SceneFigures figures_;
  uint32_t patches_ = 0, index_count_ = 0;
  std::vector<PassConstants> passes_;
  GpuBuffer vertex_buffer_, index_buffer_, uniform_buffer_;
  std::unique_ptr<DescriptorSet> descriptors_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE, counting_pipeline_ = VK_NULL_HANDLE;
};

}  // namespace
}  // namespace pom::samples::nurbs

int main(int argc, char** argv) {
  using namespace pom::samples;
  nurbs::Settings settings;
  OptionParser parser("pom_sample_nurbs",
                      "Bicubic rational B-spline patches tessellated on the CPU, drawn opaque with depth in several "
                      "passes, every patch in order (the paper's Nurbs scene).");
  parser.add("ring", &settings.ring, 4, 256, "patches around the ring");
  parser.add("tube", &settings.tube, 4, 256, "patches around the tube");
  parser.add("tess", &settings.tess, 1, 64, "quads per patch edge (2 * tess^2 triangles per patch)");
  parser.add("passes", &settings.passes, 1, 64, "passes over all patches");
  return run_sample(argc, argv, parser, [&](const VulkanContext& context, const OffscreenTarget& target, const CommonOptions&) {
    return std::make_unique<nurbs::NurbsScene>(context, target, settings);
  });
}
