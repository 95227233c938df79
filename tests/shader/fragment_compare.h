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

// The app's descriptor set 0 as the corpus fragment shaders use it: binding 0 a combined
// image sampler (mipmapped texture), binding 1 a storage buffer (side-effect tests).
struct FragmentResources {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  GpuBuffer storage;  // binding 1, zeroed before each run
};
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
