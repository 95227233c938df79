// pom_sample_march: the paper's March benchmark scene (section 5, Table 1), scaled down.
// A procedural volume (metaballs and a gyroid) is sampled on a grid, its isosurface is
// extracted on the CPU with marching cubes in 12^3-voxel subcubes, and the subcubes are
// drawn back to front, one draw each, translucent (SRC_ALPHA / ONE_MINUS_SRC_ALPHA / ADD
// on colour and alpha, no depth test), so the inner structure shows through.
#include "descriptor_set.h"
#include "fragment_counter.h"
#include "gpu_buffer.h"
#include "graphics_pipeline.h"
#include "marching_cubes.h"
#include "math.h"
#include "offscreen_target.h"
#include "sample_runner.h"
#include "vk_check.h"
#include "vulkan_context.h"

#include "march.frag.h"
#include "march.vert.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace pom::samples::march {
namespace {

constexpr uint32_t kSubcube = 12;  // voxels per subcube edge, as in the paper

struct Settings {
  uint32_t volume = 64;  // voxels per edge (the paper: 400)
  float iso = 1.0f;
  float opacity = 0.35f;
  float angle = 35.0f;  // camera azimuth, degrees
};

float field(const glm::vec3& p) {
  static const glm::vec4 balls[] = {{0.35f, 0.2f, 0.1f, 0.16f},  {-0.4f, 0.3f, -0.2f, 0.12f},
                                    {0.1f, -0.45f, 0.35f, 0.10f}, {-0.2f, -0.2f, -0.5f, 0.08f},
                                    {0.0f, 0.55f, 0.45f, 0.06f}};
  float f = 0.0f;
  for (const glm::vec4& b : balls) {
    const glm::vec3 d = p - glm::vec3(b);
    f += b.w / (glm::dot(d, d) + 1e-4f);
  }
  const glm::vec3 q = p * 6.0f;
  const float gyroid = std::sin(q.x) * std::cos(q.y) + std::sin(q.y) * std::cos(q.z) + std::sin(q.z) * std::cos(q.x);
  return f + 1.1f * gyroid * std::max(0.0f, 1.0f - glm::dot(p, p));
}

struct FrameUniforms {
  glm::mat4 view_proj;
  glm::vec4 light_dir;
  glm::vec4 params;
};

struct SubcubeDraw {
  uint32_t first_vertex, vertex_count;
  glm::vec4 tint;
  float distance;  // subcube centre to the eye
};

class MarchScene : public Scene {
 public:
  MarchScene(const VulkanContext& context, const OffscreenTarget& target, const Settings& s) : device_(context.device()) {
    const Volume volume(s.volume, field);
    const MarchingCubes cubes;
    const glm::vec3 eye(3.2f * std::sin(glm::radians(s.angle)), 1.3f, 3.2f * std::cos(glm::radians(s.angle)));
    const glm::mat4 view = glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    FrameUniforms uniforms{};
    uniforms.view_proj = vulkan_perspective(glm::radians(45.0f), float(target.width()) / float(target.height()), 0.1f, 20.0f) * view;
    uniforms.light_dir = glm::vec4(glm::normalize(glm::vec3(0.4f, 0.8f, 0.5f)), 0.0f);
    uniforms.params = glm::vec4(s.opacity, 0, 0, 0);

    std::vector<SurfaceVertex> vertices;
    const uint32_t per_axis = (s.volume + kSubcube - 1) / kSubcube;
    for (uint32_t cz = 0; cz < per_axis; ++cz)
      for (uint32_t cy = 0; cy < per_axis; ++cy)
        for (uint32_t cx = 0; cx < per_axis; ++cx) {
          const std::array<uint32_t, 3> begin{cx * kSubcube, cy * kSubcube, cz * kSubcube};
          const std::array<uint32_t, 3> end{std::min(s.volume, begin[0] + kSubcube), std::min(s.volume, begin[1] + kSubcube),
                                            std::min(s.volume, begin[2] + kSubcube)};
          const uint32_t first = uint32_t(vertices.size());
          cubes.extract(volume, s.iso, begin, end, &vertices);
          ++subcubes_;
          if (vertices.size() == first) continue;
          const glm::vec3 centre = (volume.point(begin[0], begin[1], begin[2]) + volume.point(end[0], end[1], end[2])) * 0.5f;
          const glm::vec4 tint(0.35f + 0.65f * float(cx) / float(per_axis), 0.35f + 0.65f * float(cy) / float(per_axis),
                               0.35f + 0.65f * float(cz) / float(per_axis), 1.0f);
          draws_.push_back(SubcubeDraw{first, uint32_t(vertices.size()) - first, tint, glm::length(centre - eye)});
        }
    // Back to front: the farthest subcube first.
    std::stable_sort(draws_.begin(), draws_.end(),
                     [](const SubcubeDraw& a, const SubcubeDraw& b) { return a.distance > b.distance; });

    FragmentCounter counter(target.width(), target.height());
    for (size_t i = 0; i + 2 < vertices.size(); i += 3)
      counter.add_triangle(uniforms.view_proj * glm::vec4(vertices[i].position, 1.0f),
                           uniforms.view_proj * glm::vec4(vertices[i + 1].position, 1.0f),
                           uniforms.view_proj * glm::vec4(vertices[i + 2].position, 1.0f));
    figures_.scene = "March";
    figures_.input = std::to_string(s.volume) + "^3 volume, " + std::to_string(kSubcube) + "^3-voxel subcubes (" +
                     std::to_string(draws_.size()) + " of " + std::to_string(subcubes_) + " drawn)";
    figures_.triangles = counter.triangles();
    figures_.fragments = counter.fragments();
    figures_.clipped_triangles = counter.clipped_triangles();

    vertex_buffer_ = GpuBuffer(context, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
    uniform_buffer_ = GpuBuffer(context, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, sizeof uniforms, &uniforms);
    descriptors_ = std::make_unique<DescriptorSet>(
        device_, std::vector<DescriptorBinding>{{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT}});
    descriptors_->write_uniform_buffer(0, uniform_buffer_.buffer(), sizeof uniforms);
    layout_ = create_pipeline_layout(device_, {descriptors_->layout()}, VK_SHADER_STAGE_VERTEX_BIT, sizeof(glm::vec4));
    GraphicsPipelineDescription d;
    d.vertex = shader_code(march_vert_spv);
    d.fragment = shader_code(march_frag_spv);
    d.vertex_stride = sizeof(SurfaceVertex);
    d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(SurfaceVertex, position)},
                    {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(SurfaceVertex, normal)}};
    d.blending = Blending::Alpha;
    d.layout = layout_;
    d.render_pass = target.render_pass();
    pipeline_ = create_graphics_pipeline(device_, d);
  }

  ~MarchScene() override {
    vkDestroyPipeline(device_, pipeline_, nullptr);
    vkDestroyPipelineLayout(device_, layout_, nullptr);
  }

  SceneFigures figures() const override { return figures_; }
  std::array<float, 4> clear_color() const override { return {0.04f, 0.05f, 0.09f, 1.0f}; }

  void record(VkCommandBuffer cmd, bool) const override {
    record_context_state(cmd);
    for (size_t i = 0; i < draws_.size(); ++i) record_item(cmd, i);
  }

  // --contexts: one item per subcube, in the back-to-front order. The subcubes are
  // translucent and blended without a depth test, and at this scale nearly every pair of
  // them overlaps on the screen, so the runner's total order along the view axis (each
  // subcube waits for the one behind it) is what the data needs, and it is exact.
  size_t parallel_items() const override { return draws_.size(); }

  void record_context_state(VkCommandBuffer cmd) const override {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    const VkDescriptorSet set = descriptors_->set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
    const VkBuffer buffer = vertex_buffer_.buffer();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
  }

  void record_item(VkCommandBuffer cmd, size_t item) const override {
    const SubcubeDraw& draw = draws_[item];
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof draw.tint, &draw.tint);
    vkCmdDraw(cmd, draw.vertex_count, 1, draw.first_vertex, 0);
  }

 private:
  VkDevice device_;
  SceneFigures figures_;
  std::vector<SubcubeDraw> draws_;
  uint32_t subcubes_ = 0;
  GpuBuffer vertex_buffer_, uniform_buffer_;
  std::unique_ptr<DescriptorSet> descriptors_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
};

}  // namespace
}  // namespace pom::samples::march

int main(int argc, char** argv) {
  using namespace pom::samples;
  march::Settings settings;
  OptionParser parser("pom_sample_march",
                      "Marching-cubes isosurface of a procedural volume in 12^3-voxel subcubes, drawn back to front "
                      "with transparency (the paper's March scene).");
  parser.add("volume", &settings.volume, 12, 512, "voxels per volume edge (the paper: 400)");
  parser.add("iso", &settings.iso, 0.01f, 100.0f, "isosurface value");
  parser.add("opacity", &settings.opacity, 0.0f, 1.0f, "surface alpha");
  parser.add("angle", &settings.angle, -360.0f, 360.0f, "camera azimuth in degrees");
  return run_sample(argc, argv, parser, [&](const VulkanContext& context, const OffscreenTarget& target, const CommonOptions&) {
    return std::make_unique<march::MarchScene>(context, target, settings);
  });
}
