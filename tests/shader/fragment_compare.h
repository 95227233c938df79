// Native-versus-translated fragment runs for the fragment translation tests. The native
// run draws a scene with a graphics pipeline on lavapipe (a generated pass-through vertex
// shader feeding the app's fragment shader, one RGBA32 target per colour location, no
// blending); the translated run dispatches the translator's compute shader on the quads
// and planes of the CPU reference (fragment_reference.h) and composes its per-pixel
// records into images the same way (later triangles overwrite earlier ones, discarded
// pixels leave the target alone). Images: 4 words per pixel per colour location.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fragment_reference.h"
#include "shader/translator.h"
#include "shader_gpu.h"

namespace pom::shader_test {

// The app's descriptor set 0 and push constants as the corpus fragment shaders use them.
// The set layout and push range carry FRAGMENT | COMPUTE, as the layer patches the app's
// layouts; native and translated pipelines use the very same objects.
//   binding 0  combined image sampler (mipmapped 256x256 RGBA8 texture, trilinear, repeat)
//   binding 1  storage buffer (side-effect tests), zeroed before each run
//   binding 2  uniform buffer: 64 floats, word i = ((i * 37) % 17) / 16 - 0.5
//   binding 3  read-only storage buffer: 256 uints, word i = (i * 2654435761) >> 20
//   binding 4  sampled image (the texture of binding 0), binding 5 sampler (linear,
//              nearest mip, clamp to edge): separate image and sampler
//   binding 6  uniform texel buffer, R8G8B8A8_UNORM, 64 texels of hash bytes
//   binding 7  dynamic uniform buffer, bound at kDynamicOffset: word i of the buffer =
//              float(i % 29) * 0.03125
//   binding 8  combined image sampler: a mipmapped 64x64 RGBA8 cube map (7 levels, every
//              face and level its own colours, G = 28 * level), trilinear, repeat
//   binding 9  the same cube map through a linear, nearest-mip, clamp-to-edge sampler
//   push constants: 32 bytes, FRAGMENT | COMPUTE, floats 0.75, -0.25, 0.5, 1.25, 0.1,
//              0.2, 0.3, 0.4
struct FragmentResources {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  GpuBuffer storage;  // binding 1, zeroed before each run
  VkPushConstantRange push_range{};
  std::vector<float> push_constants;
  uint32_t dynamic_offset = 0;
  // make_push_descriptor_resources: set 0 has a push-descriptor layout; these writes are
  // pushed (vkCmdPushDescriptorSetKHR) at the graphics and the compute bind point instead
  // of binding `set`, as the layer replays an app's pushes for the translated pipeline.
  bool push_descriptors = false;
  std::vector<VkWriteDescriptorSet> push_writes;  // pointers set when pushed
  std::vector<VkDescriptorImageInfo> push_images;
  std::vector<VkDescriptorBufferInfo> push_buffers;
};
inline constexpr uint32_t kDynamicOffset = 256;
FragmentResources make_fragment_resources(ShaderGpu& gpu);

// The app's set 0 as a VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR layout with
// bindings 0 (the combined image sampler) and 2 (the uniform buffer) of the above, same
// contents, FRAGMENT | COMPUTE; push constants as above. Needs VK_KHR_push_descriptor.
FragmentResources make_push_descriptor_resources(ShaderGpu& gpu);

// The static state of the samplers of bindings 0, 5, 8 and 9, as a translation request carries
// it for textureQueryLod (pom::shader::SamplerState).
std::vector<pom::shader::SamplerState> fragment_sampler_states();

using Images = std::vector<std::vector<uint32_t>>;  // per colour location

// Bits every target starts with (a float clear colour of 1234.5 / the same bits as uint).
inline constexpr uint32_t kClearBits = 0x449a5000u;

// `depth`: for shaders writing gl_FragDepth, receives the D32_SFLOAT target (native: a
// depth attachment with test ALWAYS and writes on, cleared to 1; translated: the records'
// depth words composed like the colours). A written gl_SampleMask without bit 0 drops the
// fragment (one sample per pixel) in both.
Images render_native(ShaderGpu& gpu, const std::vector<uint32_t>& fragment_spirv,
                     const pom::shader::TranslationResult& translation, const Scene& scene, FragmentResources& res,
                     std::vector<uint32_t>* depth = nullptr);

// `input_attachments[k]`: the sampled-image view bound at the layer's binding 4 + k for
// input attachment index k (fragment_wrapper.h), in SHADER_READ_ONLY_OPTIMAL.
Images render_translated(ShaderGpu& gpu, const pom::shader::TranslationResult& translation, const Scene& scene,
                         FragmentResources& res, std::vector<uint32_t>* depth = nullptr,
                         const std::vector<VkImageView>& input_attachments = {});

// "" when equal, else a summary of the differing pixels.
std::string compare_images(const Images& native, const Images& translated, uint32_t width);

// Pixels of an image that are not the clear value.
uint32_t written_pixels(const std::vector<uint32_t>& image);

}  // namespace pom::shader_test
