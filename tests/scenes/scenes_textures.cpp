// Texture scenes: a mipmapped texture minified in perspective (trilinear and nearest-mip
// samplers), a two-pass frame that renders to an image and samples it in the next pass, and
// descriptors given with vkCmdPushDescriptorSetKHR.
#include "scene_common.h"

#include "cube_map.frag.h"
#include "explicit_lod_texture.frag.h"
#include "point_sprite.frag.h"
#include "point_sprite.vert.h"
#include "textured.frag.h"
#include "tinted_texture.frag.h"

#include <algorithm>
#include <cstddef>
#include <cmath>

namespace pom::scenes {

namespace {

// RGBA8 texels of one mip level: a checkerboard in the level's own colour, so the image shows
// which levels were chosen and how they were blended.
std::vector<uint8_t> checker_level(uint32_t width, uint32_t height, uint32_t level, uint32_t cell) {
  static const uint8_t palette[8][3] = {{230, 60, 40},  {60, 200, 60},  {50, 90, 230}, {230, 210, 50},
                                        {200, 60, 220}, {40, 210, 220}, {240, 240, 240}, {120, 120, 120}};
  const uint8_t* color = palette[level % 8];
  std::vector<uint8_t> texels(size_t(width) * height * 4);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      const bool dark = ((x / cell) + (y / cell)) % 2 == 1;
      uint8_t* texel = &texels[(size_t(y) * width + x) * 4];
      for (int c = 0; c < 3; ++c) texel[c] = uint8_t(dark ? color[c] / 3 : color[c]);
      texel[3] = uint8_t(255 - 3 * x);
    }
  return texels;
}

Image mipmapped_checker_texture(GpuContext& ctx, uint32_t size) {
  std::vector<std::vector<uint8_t>> levels;
  for (uint32_t level = 0; (size >> level) >= 1; ++level) {
    const uint32_t level_size = size >> level;
    levels.push_back(checker_level(level_size, level_size, level, std::max(1u, 4u >> level)));
  }
  return create_texture(ctx, VK_FORMAT_R8G8B8A8_UNORM, size, size, levels);
}

VkDescriptorSetLayout single_sampler_layout(GpuContext& ctx, VkDescriptorSetLayoutCreateFlags flags = 0) {
  return create_set_layout(
      ctx, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}}, flags);
}

// One pass over `target`: `pipeline` with descriptor set 0 = `set` and vertex buffer 0,
// drawing `vertex_count` vertices; submitted and waited for.
void draw_one_set(GpuContext& ctx, const RenderTarget& target, VkPipeline pipeline, VkPipelineLayout layout,
                  VkDescriptorSet set, const Buffer& vertex_buffer, uint32_t vertex_count) {
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
    vkCmdDraw(cmd, vertex_count, 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
}

// Draws ranges of `vertices` (textured.vert's inputs) with textured.frag (or `fragment`)
// into a new width x height target, each range sampling `texture` through its own sampler.
struct SampledRange {
  VkSampler sampler;
  uint32_t first_vertex;
  uint32_t vertex_count;
};
SceneOutput render_textured_ranges(GpuContext& ctx, uint32_t width, uint32_t height, const Image& texture,
                                   const std::vector<TexturedVertex>& vertices,
                                   const std::vector<SampledRange>& ranges,
                                   VkShaderModule fragment = VK_NULL_HANDLE) {
  RenderTarget target = create_render_target(ctx, width, height);
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkDescriptorSetLayout set_layout = single_sampler_layout(ctx);
  const uint32_t count = static_cast<uint32_t>(ranges.size());
  VkDescriptorPool pool = create_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, count}}, count);
  std::vector<VkDescriptorSet> sets;
  for (const SampledRange& range : ranges) {
    sets.push_back(allocate_descriptor_set(ctx, pool, set_layout));
    write_image_descriptor(ctx, sets.back(), 0, texture.view, range.sampler);
  }
  VkPipelineLayout layout = create_pipeline_layout(ctx, {set_layout});
  if (!fragment) fragment = create_shader(ctx, textured_frag_spv);
  VkPipeline pipeline = textured_pipeline(ctx, layout, fragment, width, height)
                            .render_pass(target.render_pass)
                            .build(ctx);
  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    for (size_t i = 0; i < ranges.size(); ++i) {
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &sets[i], 0, nullptr);
      vkCmdDraw(cmd, ranges[i].vertex_count, 1, ranges[i].first_vertex, 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// A floor in perspective (near edge at the bottom, w = 1; far edge near the top, w = 5)
// and a flat quad in the top-left corner, strongly minified: 6 vertices each.
std::vector<TexturedVertex> floor_and_minified_quad() {
  const float far_w = 5.0f;
  return {
      {-1.3f, 1.0f, 0.5f, 1.0f, 0.0f, 0.0f},
      {1.3f, 1.0f, 0.5f, 1.0f, 5.0f, 0.0f},
      {0.4f * far_w, -0.75f * far_w, 0.5f * far_w, far_w, 5.0f, 14.0f},
      {-1.3f, 1.0f, 0.5f, 1.0f, 0.0f, 0.0f},
      {0.4f * far_w, -0.75f * far_w, 0.5f * far_w, far_w, 5.0f, 14.0f},
      {-0.4f * far_w, -0.75f * far_w, 0.5f * far_w, far_w, 0.0f, 14.0f},
      {-0.98f, -0.98f, 0.5f, 1.0f, 0.0f, 0.0f},
      {-0.45f, -0.98f, 0.5f, 1.0f, 7.0f, 0.0f},
      {-0.45f, -0.55f, 0.5f, 1.0f, 7.0f, 5.0f},
      {-0.98f, -0.98f, 0.5f, 1.0f, 0.0f, 0.0f},
      {-0.45f, -0.55f, 0.5f, 1.0f, 7.0f, 5.0f},
      {-0.98f, -0.55f, 0.5f, 1.0f, 0.0f, 5.0f},
  };
}

// A 64x64 texture with all 7 levels from the CPU on a floor in perspective (LOD varies across
// it), sampled trilinearly, plus a flat quad sampled with nearest-mip, nearest filtering and
// maxLod 2.
SceneOutput render_mipmapped_texture(GpuContext& ctx) {
  const uint32_t width = 129, height = 97;
  Image texture = mipmapped_checker_texture(ctx, 64);
  VkSampler trilinear = create_sampler(ctx, {});
  SamplerDesc nearest_desc;
  nearest_desc.mag_filter = nearest_desc.min_filter = VK_FILTER_NEAREST;
  nearest_desc.mipmap_mode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  nearest_desc.max_lod = 2.0f;
  VkSampler nearest = create_sampler(ctx, nearest_desc);

  const std::vector<TexturedVertex> vertices = floor_and_minified_quad();

  return render_textured_ranges(ctx, width, height, texture, vertices, {{trilinear, 0, 6}, {nearest, 6, 6}});
}

// Anisotropic filtering (maxAnisotropy 8, as the Sascha Willems samples ask for): llvmpipe
// filters such samples with its elliptical (EWA) path, whose footprint it takes from the
// coordinates' own quad differences. A floor in strong perspective, a strongly minified
// quad, and a fan of thin slivers whose quads are mostly helper pixels.
SceneOutput render_anisotropic_texture(GpuContext& ctx) {
  const uint32_t width = 129, height = 97;
  Image texture = mipmapped_checker_texture(ctx, 64);
  SamplerDesc aniso_desc;
  aniso_desc.address_mode = VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
  aniso_desc.max_lod = 11.0f;
  aniso_desc.max_anisotropy = 8.0f;
  VkSampler aniso = create_sampler(ctx, aniso_desc);

  std::vector<TexturedVertex> vertices = floor_and_minified_quad();

  for (int i = 0; i < 12; ++i) {
    const float a = 0.13f * float(i), b = a + 0.021f;
    vertices.push_back({0.55f, -0.6f, 0.3f, 1.0f, 0.3f * float(i), 0.1f});
    vertices.push_back({0.55f + 0.4f * std::cos(a), -0.6f + 0.5f * std::sin(a), 0.3f, 1.0f, 2.0f, 3.0f + float(i)});
    vertices.push_back({0.55f + 0.4f * std::cos(b), -0.6f + 0.5f * std::sin(b), 0.3f, 1.0f, 2.5f, 0.5f * float(i)});
  }
  return render_textured_ranges(ctx, width, height, texture, vertices,
                                {{aniso, 0, static_cast<uint32_t>(vertices.size())}});
}

// LODs the shader gives (textureLod with a LOD varying per pixel, textureGrad with
// stretched gradients, texture() with a bias) on the anisotropic_texture floor and quad,
// through a trilinear sampler or an anisotropic one (maxAnisotropy 8); with
// `unused_other_kind` the device also has a sampler of the other kind, which no draw uses.
SceneOutput render_explicit_lod_in(GpuContext& ctx, float max_anisotropy, bool unused_other_kind = false) {
  const uint32_t width = 129, height = 97;
  Image texture = mipmapped_checker_texture(ctx, 64);
  SamplerDesc desc;
  desc.max_lod = 11.0f;
  desc.max_anisotropy = max_anisotropy;
  VkSampler sampler = create_sampler(ctx, desc);
  if (unused_other_kind) {
    SamplerDesc other = desc;
    other.max_anisotropy = max_anisotropy > 1.0f ? 1.0f : 8.0f;
    create_sampler(ctx, other);
  }
  const std::vector<TexturedVertex> vertices = floor_and_minified_quad();
  return render_textured_ranges(ctx, width, height, texture, vertices,
                                {{sampler, 0, static_cast<uint32_t>(vertices.size())}},
                                create_shader(ctx, explicit_lod_texture_frag_spv));
}
SceneOutput render_explicit_lod_texture(GpuContext& ctx) { return render_explicit_lod_in(ctx, 1.0f); }
SceneOutput render_anisotropic_explicit_lod(GpuContext& ctx) { return render_explicit_lod_in(ctx, 8.0f); }
// The layer knows the device's samplers, not the one a draw binds, and a biased sample's
// LOD differs with anisotropy: with samplers of both kinds the pass goes to the driver.
SceneOutput render_biased_sample_mixed_samplers(GpuContext& ctx) { return render_explicit_lod_in(ctx, 1.0f, true); }

// One pipeline drawing the anisotropic_texture floor twice: first (its own submit) with a
// trilinear sampler while the device has no anisotropic one, then, after the anisotropic
// sampler is created, with it into a second target. The layer translates a pass without
// the EWA path's second sample only while no sampler filters anisotropically
// (FragmentWrapperOptions::anisotropic_samplers), so the second pass must not reuse the
// first one's translation.
SceneOutput render_anisotropic_sampler_created_later(GpuContext& ctx) {
  const uint32_t width = 129, height = 97;
  Image texture = mipmapped_checker_texture(ctx, 64);
  const std::vector<TexturedVertex> vertices = floor_and_minified_quad();
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkDescriptorSetLayout set_layout = single_sampler_layout(ctx);
  VkDescriptorPool pool = create_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2}}, 2);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {set_layout});
  RenderTarget first = create_render_target(ctx, width, height);
  RenderTarget second = create_render_target(ctx, width, height);
  VkPipeline pipeline = textured_pipeline(ctx, layout, create_shader(ctx, textured_frag_spv), width, height)
                            .render_pass(first.render_pass)
                            .build(ctx);
  auto draw_floor = [&](const RenderTarget& target, VkSampler sampler) {
    VkDescriptorSet set = allocate_descriptor_set(ctx, pool, set_layout);
    write_image_descriptor(ctx, set, 0, texture.view, sampler);
    draw_one_set(ctx, target, pipeline, layout, set, vertex_buffer, static_cast<uint32_t>(vertices.size()));
  };
  draw_floor(first, create_sampler(ctx, {}));
  SamplerDesc aniso_desc;
  aniso_desc.max_lod = 11.0f;
  aniso_desc.max_anisotropy = 8.0f;
  draw_floor(second, create_sampler(ctx, aniso_desc));
  SceneOutput output = read_target(ctx, first);
  output.colors.push_back(read_target(ctx, second).colors.at(0));
  return output;
}

// A 32x32 cube map with all 6 levels, each face and level its own checkerboard colours.
Image checker_cube_texture(GpuContext& ctx, uint32_t size) {
  std::vector<std::vector<uint8_t>> levels;
  for (uint32_t level = 0; (size >> level) >= 1; ++level) {
    const uint32_t s = size >> level;
    std::vector<uint8_t> texels;
    for (uint32_t face = 0; face < 6; ++face)
      for (uint32_t y = 0; y < s; ++y)
        for (uint32_t x = 0; x < s; ++x) {
          const bool dark = ((x / std::max(1u, 4u >> level)) ^ (y / std::max(1u, 4u >> level))) & 1u;
          texels.push_back(uint8_t(40 * face + (dark ? 0 : 30)));
          texels.push_back(uint8_t(255 - 36 * level - (dark ? 50 : 0)));
          texels.push_back(uint8_t(19 * x + 7 * y));
          texels.push_back(255);
        }
    levels.push_back(std::move(texels));
  }
  return create_texture(ctx, VK_FORMAT_R8G8B8A8_UNORM, size, size, levels, true);
}

// A cube map sampled with implicit LOD across face edges: a large pair of triangles whose
// directions sweep three faces (magnified to mildly minified), and a small triangle whose
// directions span almost the whole sphere (strongly minified). llvmpipe's seamless filter
// decides per 8-pixel SIMD vector near face edges, which the machine reproduces by shading
// llvmpipe's quad pairs together (FragmentOutputLayout::simd_quad_pairs).
SceneOutput render_cube_map(GpuContext& ctx) {
  const uint32_t width = 98, height = 75;
  // A float target: the face-edge decision changes results by an ulp, which 8-bit UNORM
  // would mostly round away.
  RenderTarget target = create_render_target(ctx, width, height, VK_FORMAT_UNDEFINED, VK_FORMAT_R32G32B32A32_SFLOAT);
  Image texture = checker_cube_texture(ctx, 32);
  SamplerDesc clamp;
  clamp.address_mode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  VkSampler trilinear = create_sampler(ctx, clamp);
  const std::vector<ColorVertex> vertices = {
      {-0.95f, -0.9f, 0.5f, -1.4f, -0.7f, 1.0f, 1}, {0.95f, -0.9f, 0.5f, 1.3f, -0.9f, 0.8f, 1},
      {0.95f, 0.8f, 0.5f, 1.1f, 1.2f, 0.9f, 1},     {-0.95f, -0.9f, 0.5f, -1.4f, -0.7f, 1.0f, 1},
      {0.95f, 0.8f, 0.5f, 1.1f, 1.2f, 0.9f, 1},     {-0.95f, 0.8f, 0.5f, -1.2f, 1.1f, 1.1f, 1},
      {0.3f, 0.55f, 0.4f, -1.0f, 0.2f, -1.0f, 1},   {0.9f, 0.6f, 0.4f, 1.0f, -0.3f, 0.9f, 1},
      {0.6f, 0.95f, 0.4f, 0.1f, 1.0f, 0.1f, 1},
  };
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);
  VkDescriptorSetLayout set_layout = single_sampler_layout(ctx);
  VkDescriptorPool pool = create_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}}, 1);
  VkDescriptorSet set = allocate_descriptor_set(ctx, pool, set_layout);
  write_image_descriptor(ctx, set, 0, texture.view, trilinear);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {set_layout});
  VkPipeline pipeline = color_vertex_pipeline(ctx, layout, width, height, create_shader(ctx, cube_map_frag_spv))
                            .render_pass(target.render_pass)
                            .build(ctx);
  draw_one_set(ctx, target, pipeline, layout, set, vertex_buffer, 9);
  return read_target(ctx, target);
}

// Pass 1 renders random triangles into a 61x53 image whose render pass leaves it in
// SHADER_READ_ONLY_OPTIMAL; pass 2, in the same command buffer, draws it magnified on one quad
// and rotated with mirrored-repeat coordinates on another. Both images are compared.
SceneOutput render_multi_pass(GpuContext& ctx) {
  const uint32_t width = 129, height = 97;
  const uint32_t offscreen_width = 61, offscreen_height = 53;
  RenderTarget target = create_render_target(ctx, width, height);

  Image offscreen = create_color_target(ctx, VK_FORMAT_R8G8B8A8_UNORM, offscreen_width, offscreen_height);
  AttachmentDesc offscreen_desc;
  offscreen_desc.final_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  VkRenderPass offscreen_pass = RenderPassBuilder().color(offscreen_desc).build(ctx);
  VkFramebuffer offscreen_framebuffer =
      create_framebuffer(ctx, offscreen_pass, {offscreen.view}, offscreen_width, offscreen_height);

  std::vector<ColorVertex> triangles;
  SceneRandom random(8);
  for (int triangle = 0; triangle < 9; ++triangle) {
    const float color[4] = {random.next(), random.next(), random.next(), 1.0f};
    for (int corner = 0; corner < 3; ++corner)
      triangles.push_back({random.next() * 2.2f - 1.1f, random.next() * 2.2f - 1.1f, 0.5f, color[0], color[1],
                           color[2], color[3]});
  }
  const std::vector<TexturedVertex> quads = {
      {-0.95f, -0.9f, 0.5f, 1, 0.1f, 0.1f}, {0.1f, -0.9f, 0.5f, 1, 0.6f, 0.1f}, {0.1f, 0.6f, 0.5f, 1, 0.6f, 0.7f},
      {-0.95f, -0.9f, 0.5f, 1, 0.1f, 0.1f}, {0.1f, 0.6f, 0.5f, 1, 0.6f, 0.7f},  {-0.95f, 0.6f, 0.5f, 1, 0.1f, 0.7f},
      {0.55f, -0.95f, 0.5f, 1, -0.5f, -0.5f}, {0.98f, -0.1f, 0.5f, 1, 1.5f, -0.5f}, {0.5f, 0.95f, 0.5f, 1, 1.5f, 1.5f},
      {0.55f, -0.95f, 0.5f, 1, -0.5f, -0.5f}, {0.5f, 0.95f, 0.5f, 1, 1.5f, 1.5f},   {0.15f, 0.3f, 0.5f, 1, -0.5f, 1.5f},
  };
  Buffer triangle_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, triangles);
  Buffer quad_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, quads);

  SamplerDesc sampler_desc;
  sampler_desc.address_mode = VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
  VkSampler sampler = create_sampler(ctx, sampler_desc);
  VkDescriptorSetLayout set_layout = single_sampler_layout(ctx);
  VkDescriptorPool pool = create_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}}, 1);
  VkDescriptorSet set = allocate_descriptor_set(ctx, pool, set_layout);
  write_image_descriptor(ctx, set, 0, offscreen.view, sampler);

  VkPipelineLayout no_sets = create_pipeline_layout(ctx, {});
  VkPipelineLayout with_texture = create_pipeline_layout(ctx, {set_layout});
  VkPipeline triangle_pipeline =
      color_vertex_pipeline(ctx, no_sets, offscreen_width, offscreen_height).render_pass(offscreen_pass).build(ctx);
  VkPipeline quad_pipeline = textured_pipeline(ctx, with_texture, create_shader(ctx, textured_frag_spv), width, height)
                                 .render_pass(target.render_pass)
                                 .build(ctx);

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    const VkClearValue clear{{{0.9f, 0.9f, 0.85f, 1.0f}}};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = offscreen_pass;
    begin.framebuffer = offscreen_framebuffer;
    begin.renderArea = {{0, 0}, {offscreen_width, offscreen_height}};
    begin.clearValueCount = 1;
    begin.pClearValues = &clear;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    const VkDeviceSize zero = 0;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, triangle_pipeline);
    vkCmdBindVertexBuffers(cmd, 0, 1, &triangle_buffer.buffer, &zero);
    vkCmdDraw(cmd, static_cast<uint32_t>(triangles.size()), 1, 0, 0);
    vkCmdEndRenderPass(cmd);

    // The offscreen pass's dependency to EXTERNAL makes its writes visible to fragment reads.
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, quad_pipeline);
    vkCmdBindVertexBuffers(cmd, 0, 1, &quad_buffer.buffer, &zero);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, with_texture, 0, 1, &set, 0, nullptr);
    vkCmdDraw(cmd, static_cast<uint32_t>(quads.size()), 1, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  SceneOutput output = read_target(ctx, target);
  output.colors.push_back(read_color(ctx, offscreen, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, "pass1"));
  return output;
}

// A push-descriptor set (uniform buffer + combined image sampler) pushed three times with
// vkCmdPushDescriptorSetKHR, with different UBO offsets, textures and samplers per draw;
// with `with_template`, by vkCmdPushDescriptorSetWithTemplateKHR from a struct holding both
// (as zink pushes its uniform buffers).
SceneOutput render_push_descriptor(GpuContext& ctx, bool with_template) {
  const uint32_t width = 85, height = 65;
  RenderTarget target = create_render_target(ctx, width, height);
  Image textures[2] = {
      create_texture(ctx, VK_FORMAT_R8G8B8A8_UNORM, 16, 12, {checker_level(16, 12, 0, 3)}),
      create_texture(ctx, VK_FORMAT_R8G8B8A8_UNORM, 16, 12, {checker_level(16, 12, 4, 2)}),
  };
  SamplerDesc nearest_desc;
  nearest_desc.mag_filter = nearest_desc.min_filter = VK_FILTER_NEAREST;
  const VkSampler samplers[2] = {create_sampler(ctx, {}), create_sampler(ctx, nearest_desc)};

  // Tints at 256-byte steps (a multiple of any minUniformBufferOffsetAlignment).
  const VkDeviceSize tint_stride = 256;
  POM_CHECK(ctx.properties().limits.minUniformBufferOffsetAlignment <= tint_stride, "UBO alignment above 256");
  std::vector<float> tints(3 * tint_stride / sizeof(float), 0.0f);
  const float tint_values[3][8] = {{1, 1, 1, 1, 0, 0, 0, 0},
                                   {0.5f, 1, 0.5f, 1, 0.2f, 0, 0.3f, 0},
                                   {1.2f, 0.6f, 0.3f, 0.8f, 0, 0.1f, 0, 0.1f}};
  for (int i = 0; i < 3; ++i) std::copy(tint_values[i], tint_values[i] + 8, &tints[i * tint_stride / sizeof(float)]);
  Buffer tint_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, tints);

  std::vector<TexturedVertex> vertices;
  const float rects[3][4] = {{-0.95f, -0.9f, -0.1f, 0.2f}, {0.0f, -0.95f, 0.9f, 0.1f}, {-0.6f, 0.25f, 0.7f, 0.95f}};
  for (const auto& r : rects) {
    const TexturedVertex corners[4] = {{r[0], r[1], 0.5f, 1, 0, 0}, {r[2], r[1], 0.5f, 1, 1.5f, 0},
                                       {r[2], r[3], 0.5f, 1, 1.5f, 1.2f}, {r[0], r[3], 0.5f, 1, 0, 1.2f}};
    for (int index : {0, 1, 2, 0, 2, 3}) vertices.push_back(corners[index]);
  }
  Buffer vertex_buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices);

  VkDescriptorSetLayout set_layout = create_set_layout(
      ctx,
      {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
       {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}},
      VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {set_layout});
  VkPipeline pipeline = textured_pipeline(ctx, layout, create_shader(ctx, tinted_texture_frag_spv), width, height)
                            .render_pass(target.render_pass)
                            .build(ctx);

  // The template's data: both descriptors in one struct, the image info after padding.
  struct PushData {
    VkDescriptorBufferInfo tint;
    uint64_t padding;
    VkDescriptorImageInfo image;
  };
  VkDescriptorUpdateTemplate push_template = VK_NULL_HANDLE;
  auto push_with_template = reinterpret_cast<PFN_vkCmdPushDescriptorSetWithTemplateKHR>(
      vkGetDeviceProcAddr(ctx.device(), "vkCmdPushDescriptorSetWithTemplateKHR"));
  if (with_template) {
    POM_CHECK(push_with_template != nullptr, "vkCmdPushDescriptorSetWithTemplateKHR not found");
    const VkDescriptorUpdateTemplateEntry entries[2] = {
        {0, 0, 1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, offsetof(PushData, tint), sizeof(PushData)},
        {1, 0, 1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, offsetof(PushData, image), sizeof(PushData)}};
    VkDescriptorUpdateTemplateCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_UPDATE_TEMPLATE_CREATE_INFO};
    info.descriptorUpdateEntryCount = 2;
    info.pDescriptorUpdateEntries = entries;
    info.templateType = VK_DESCRIPTOR_UPDATE_TEMPLATE_TYPE_PUSH_DESCRIPTORS_KHR;
    info.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    info.pipelineLayout = layout;
    info.set = 0;
    POM_CHECK_VK(vkCreateDescriptorUpdateTemplate(ctx.device(), &info, nullptr, &push_template));
    ctx.defer_destroy([&ctx, push_template] { vkDestroyDescriptorUpdateTemplate(ctx.device(), push_template, nullptr); });
  }

  submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
    begin_render_pass(cmd, target);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer.buffer, &zero);
    for (uint32_t draw = 0; draw < 3; ++draw) {
      const VkDescriptorBufferInfo tint{tint_buffer.buffer, draw * tint_stride, 8 * sizeof(float)};
      const VkDescriptorImageInfo image{samplers[draw % 2], textures[draw == 2 ? 0 : draw].view,
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
      if (with_template) {
        const PushData data{tint, 0, image};
        push_with_template(cmd, push_template, layout, 0, &data);
        vkCmdDraw(cmd, 6, 1, 6 * draw, 0);
        continue;
      }
      VkWriteDescriptorSet writes[2]{};
      writes[0].sType = writes[1].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
      writes[0].dstBinding = 0;
      writes[0].descriptorCount = 1;
      writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
      writes[0].pBufferInfo = &tint;
      writes[1].dstBinding = 1;
      writes[1].descriptorCount = 1;
      writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
      writes[1].pImageInfo = &image;
      ctx.cmd_push_descriptor_set(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 2, writes);
      vkCmdDraw(cmd, 6, 1, 6 * draw, 0);
    }
    vkCmdEndRenderPass(cmd);
  });
  return read_target(ctx, target);
}

// A particle system's point sprites (as Sascha Willems' computeparticles draws them): many
// size-8 points at the far plane (z = w = 1), added up (ONE, ONE), each a sprite texture at
// gl_PointCoord tinted by a gradient ramp; many points straddle the edges.
SceneOutput render_point_sprites(GpuContext& ctx, uint32_t point_count) {
  const uint32_t width = 131, height = 77;
  RenderTarget target = create_render_target(ctx, width, height);
  Image sprite = mipmapped_checker_texture(ctx, 16);
  std::vector<uint8_t> ramp;
  for (uint32_t x = 0; x < 32; ++x)
    for (uint32_t c = 0; c < 4; ++c) ramp.push_back(uint8_t((x * 8 * (c + 1) + 40 * c) & 0xff));
  Image gradient = create_texture(ctx, VK_FORMAT_R8G8B8A8_UNORM, 32, 1, {ramp});
  VkSampler sampler = create_sampler(ctx, {});

  std::vector<ColorVertex> points;
  SceneRandom random(2026);
  for (uint32_t k = 0; k < point_count; ++k) {
    const float x = random.next() * 2.1f - 1.05f, y = random.next() * 2.1f - 1.05f;
    points.push_back({x, y, 0.0f, x * 0.5f + random.next() * 0.1f, 0, 0, 0});
  }
  Buffer buffer = create_buffer_from(ctx, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, points);

  VkDescriptorSetLayout set_layout =
      create_set_layout(ctx, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
                              {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}});
  VkDescriptorPool pool = create_descriptor_pool(ctx, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2}}, 1);
  VkDescriptorSet set = allocate_descriptor_set(ctx, pool, set_layout);
  write_image_descriptor(ctx, set, 0, sprite.view, sampler);
  write_image_descriptor(ctx, set, 1, gradient.view, sampler);
  VkPipelineLayout layout = create_pipeline_layout(ctx, {set_layout});

  VkPipelineColorBlendAttachmentState additive = opaque_blend();
  additive.blendEnable = VK_TRUE;
  additive.srcColorBlendFactor = additive.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
  additive.srcAlphaBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
  additive.dstAlphaBlendFactor = VK_BLEND_FACTOR_DST_ALPHA;
  additive.colorBlendOp = additive.alphaBlendOp = VK_BLEND_OP_ADD;
  VkPipeline pipeline =
      PipelineBuilder(layout, create_shader(ctx, point_sprite_vert_spv), create_shader(ctx, point_sprite_frag_spv))
          .vertex_binding(0, sizeof(ColorVertex))
          .vertex_attribute(0, 0, VK_FORMAT_R32G32_SFLOAT, 0)
          .vertex_attribute(1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 3 * sizeof(float))
          .topology(VK_PRIMITIVE_TOPOLOGY_POINT_LIST)
          .blend(additive)
          .viewport(width, height)
          .render_pass(target.render_pass)
          .build(ctx);
  draw_one_set(ctx, target, pipeline, layout, set, buffer, static_cast<uint32_t>(points.size()));
  return read_target(ctx, target);
}

}  // namespace

std::vector<Scene> texture_scenes() {
  return {
      {"mipmapped_texture", "7-level texture from CPU data, minified in perspective, trilinear and nearest-mip samplers",
       render_mipmapped_texture},
      {"anisotropic_texture", "maxAnisotropy 8 sampler (llvmpipe's EWA filter): perspective floor, minified quad, slivers",
       render_anisotropic_texture},
      {"explicit_lod_texture", "textureLod (LOD varying per pixel), textureGrad (stretched gradients), bias",
       render_explicit_lod_texture},
      {"anisotropic_explicit_lod", "textureLod, textureGrad and a bias through a maxAnisotropy 8 sampler",
       render_anisotropic_explicit_lod},
      {"biased_sample_mixed_samplers",
       "explicit_lod_texture while the device also has an anisotropic sampler (goes to the driver)",
       render_biased_sample_mixed_samplers},
      {"anisotropic_sampler_created_later",
       "one pipeline drawn with a trilinear sampler, then with an anisotropic one created after the first submit",
       render_anisotropic_sampler_created_later},
      {"cube_map", "6-level cube map sampled with implicit LOD across face edges, magnified and minified",
       render_cube_map},
      {"multi_pass", "render to an image in pass 1, sample it in pass 2 (same command buffer), mirrored repeat",
       render_multi_pass},
      {"push_descriptor", "vkCmdPushDescriptorSetKHR with a uniform buffer and a combined image sampler",
       [](GpuContext& ctx) { return render_push_descriptor(ctx, false); }},
      {"push_descriptor_template", "vkCmdPushDescriptorSetWithTemplateKHR (a uniform buffer and a combined image "
                                   "sampler in one struct) inside the render pass",
       [](GpuContext& ctx) { return render_push_descriptor(ctx, true); }},
      {"point_sprites", "1200 size-8 point sprites at the far plane, gl_PointCoord texture, additive blending",
       [](GpuContext& ctx) { return render_point_sprites(ctx, 1200); }},
  };
}

}  // namespace pom::scenes
