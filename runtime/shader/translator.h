// pom_shader's public interface: turns an application's vertex or fragment shader (its
// VkShaderModule code, entry point name, specialization and the pipeline state the
// wrapper depends on) into a complete compute shader, or refuses with a reason.
//
//   ShaderTranslator translator;              // one per device; thread-safe
//   TranslationResult r = translator.translate_vertex(request);
//   if (!r.ok) { log(r.message); fall back to the driver for this pipeline; }
//   else create a compute pipeline from r.spirv (set r.layer_set holds the layer's
//        resources: vertex_wrapper.h / fragment_wrapper.h give their layouts)
//
// `message` starts with "unsupported: " when the shader or state is outside what the
// translator handles, "error: " when the input itself is malformed. Results are cached by
// (module hash, entry point, specialization, interface signature); glslang is initialised
// once per process (call initialize_glslang() early to take its cost off the first draw).
#pragma once

#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "shader/fragment_wrapper.h"
#include "shader/shader_interface.h"
#include "shader/spirv_tools.h"
#include "shader/vertex_wrapper.h"

namespace pom::shader {

struct ShaderSource {
  const uint32_t* code = nullptr;  // VkShaderModuleCreateInfo::pCode
  size_t size_bytes = 0;           // ::codeSize
  std::string entry_point = "main";
  const VkSpecializationInfo* specialization = nullptr;  // may be null
};

struct VertexRequest {
  ShaderSource source;
  VertexInputState input;
  uint32_t layer_set = 0;  // first set index after the app's
};

struct FragmentRequest {
  ShaderSource source;
  FragmentWrapperOptions options;
};

struct TranslationResult {
  bool ok = false;
  std::string message;
  SpirvWords spirv;           // the compute shader, entry point "main"
  ShaderInterface interface;  // what the app's shader declared
  records::VertexLayout vertex_layout;   // vertex stage
  FragmentOutputLayout fragment_layout;  // fragment stage
  bool from_cache = false;
};

// The SpecId -> value-bits map of a VkSpecializationInfo (values of 1, 2, 4 or 8 bytes).
std::unordered_map<uint32_t, std::vector<uint32_t>> specialization_values(const VkSpecializationInfo* info);

class ShaderTranslator {
 public:
  TranslationResult translate_vertex(const VertexRequest& request);
  TranslationResult translate_fragment(const FragmentRequest& request);

  size_t cache_size() const;

 private:
  // A copy of the cached result for `key`, marked from_cache.
  std::optional<TranslationResult> lookup(const std::string& key) const;
  void store(const std::string& key, const TranslationResult& result);

  mutable std::mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<const TranslationResult>> cache_;
  std::unordered_map<std::string, SpirvWords> wrapper_cache_;  // by GLSL text and linkage
  friend struct TranslatorInternals;
};

// Pre-link steps shared by both stages: copy, freeze specialization, parse, rewrite.
// Exposed for tests and the benchmark.
bool prepare_module(const ShaderSource& source, spv::ExecutionModel stage, SpirvModule* module,
                    ShaderInterface* iface, std::string* message);

}  // namespace pom::shader
