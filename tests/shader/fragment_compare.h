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
//   push constants: 32 bytes, FRAGMENT | COMPUTE, floats 0.75, -0.25, 0.5, 1.25, 0.1,
//              0.2, 0.3, 0.4
struct FragmentResources {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  GpuBuffer storage;  // binding 1, zeroed before each run
  VkPushConstantRange push_range{};
  std::vector<float> push_constants;
  uint32_t dynamic_offset = 0;
};
inline constexpr uint32_t kDynamicOffset = 256;
FragmentResources make_fragment_resources(ShaderGpu& gpu);

using Images = std::vector<std::vector<uint32_t>>;  // per colour location

// Bits every target starts with (a float clear colour of 1234.5 / the same bits as uint).
inline constexpr uint32_t kClearBits = 0x449a5000u;

Images render_native(ShaderGpu& gpu, const std::vector<uint32_t>& fragment_spirv,
                     const pom::shader::TranslationResult& translation, const Scene& scene, FragmentResources& res);

Images render_translated(ShaderGpu& gpu, const pom::shader::TranslationResult& translation, const Scene& scene,
                         FragmentResources& res);

// "" when equal, else a summary of the differing pixels.
std::string compare_images(const Images& native, const Images& translated, uint32_t width);

// Pixels of an image that are not the clear value.
uint32_t written_pixels(const std::vector<uint32_t>& image);

}  // namespace pom::shader_test
