// ShaderTranslator: the per-stage translation pipeline and its caches (see translator.h).
//   app SPIR-V -> freeze specialization -> interface rewrite (+ fragment rewrites)
//   -> generated GLSL wrapper (compiled once per signature) -> SPIRV-Tools link -> result
#include "shader/translator.h"

#include <cstring>
#include <functional>
#include <optional>
#include <sstream>

#include "shader/fragment_rewriter.h"
#include "shader/interface_rewriter.h"
#include "shader/wrapper_linkage.h"

namespace pom::shader {
namespace {

// FNV-1a over bytes: cheap and stable, used for cache keys.
uint64_t hash_bytes(const void* data, size_t size, uint64_t h = 1469598103934665603ull) {
  const uint8_t* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

std::string source_key(const ShaderSource& source, const char* stage) {
  std::ostringstream key;
  key << stage << ':' << std::hex << hash_bytes(source.code, source.size_bytes) << ':' << source.size_bytes << ':'
      << source.entry_point << ':';
  for (const auto& [id, bits] : specialization_values(source.specialization)) {
    key << id << '=';
    for (uint32_t w : bits) key << w << ',';
  }
  return key.str();
}

}  // namespace

std::unordered_map<uint32_t, std::vector<uint32_t>> specialization_values(const VkSpecializationInfo* info) {
  std::unordered_map<uint32_t, std::vector<uint32_t>> values;
  if (!info) return values;
  for (uint32_t i = 0; i < info->mapEntryCount; ++i) {
    const VkSpecializationMapEntry& entry = info->pMapEntries[i];
    const uint8_t* bytes = static_cast<const uint8_t*>(info->pData) + entry.offset;
    std::vector<uint32_t> words((entry.size + 3) / 4, 0u);
    if (entry.size == 1 || entry.size == 2) {
      // A bool or small int constant: zero-extended into one word.
      uint32_t v = 0;
      std::memcpy(&v, bytes, entry.size);
      words = {v};
    } else {
      std::memcpy(words.data(), bytes, entry.size);
    }
    values[entry.constantID] = words;
  }
  return values;
}

bool prepare_module(const ShaderSource& source, spv::ExecutionModel stage, SpirvModule* module,
                    ShaderInterface* iface, std::string* message) {
  if (!source.code || source.size_bytes < 20 || source.size_bytes % 4 != 0) {
    *message = "error: shader code is empty or not a whole number of words";
    return false;
  }
  SpirvWords words(source.code, source.code + source.size_bytes / 4);
  SpirvWords frozen;
  if (!freeze_specialization(words, specialization_values(source.specialization), &frozen, message)) return false;
  if (!module->parse(frozen.data(), frozen.size(), message)) {
    *message = "error: " + *message;
    return false;
  }
  RewriteOutcome outcome = rewrite_interface(*module, stage, source.entry_point);
  if (!outcome.ok) {
    *message = outcome.message;
    return false;
  }
  *iface = std::move(outcome.interface);
  return true;
}

std::optional<TranslationResult> ShaderTranslator::lookup(const std::string& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = cache_.find(key);
  if (it == cache_.end()) return std::nullopt;
  TranslationResult copy = *it->second;
  copy.from_cache = true;
  return copy;
}

void ShaderTranslator::store(const std::string& key, const TranslationResult& result) {
  std::lock_guard<std::mutex> lock(mutex_);
  cache_[key] = std::make_shared<const TranslationResult>(result);
}

size_t ShaderTranslator::cache_size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cache_.size();
}

struct TranslatorInternals {
  // Compiles (or reuses) the wrapper and links it with the rewritten app module.
  static bool link_with_wrapper(ShaderTranslator& translator, const SpirvModule& app, uint32_t spirv_version,
                                const std::string& glsl, const WrapperLinkage& linkage, SpirvWords* out,
                                std::string* message) {
    // The linkage changes the wrapper's module (which helpers are exported, which
    // variables imported), so it is part of the key: two shaders with the same wrapper
    // text may call different helpers.
    std::string key = glsl;
    for (const std::vector<std::string>* names :
         {&linkage.imported_variables, &linkage.imported_functions, &linkage.exported_functions}) {
      key += "\n//";
      for (const std::string& name : *names) key += ' ' + name;
    }
    SpirvWords wrapper_words;
    {
      std::lock_guard<std::mutex> lock(translator.mutex_);
      auto it = translator.wrapper_cache_.find(key);
      if (it != translator.wrapper_cache_.end()) wrapper_words = it->second;
    }
    if (wrapper_words.empty()) {
      SpirvWords compiled;
      std::string log;
      if (!compile_glsl_compute(glsl, spirv_version, &compiled, &log)) {
        *message = "error: wrapper did not compile: " + log + "\n" + glsl;
        return false;
      }
      SpirvModule wrapper;
      if (!wrapper.parse(compiled.data(), compiled.size(), message)) return false;
      if (!apply_wrapper_linkage(wrapper, linkage, message)) return false;
      wrapper_words = wrapper.serialize();
      std::lock_guard<std::mutex> lock(translator.mutex_);
      translator.wrapper_cache_[key] = wrapper_words;
    }
    // The linker needs one version: the wrapper is compiled for at least SPIR-V 1.3 (quad
    // subgroup operations), applications ship 1.0 modules too (most of the traces). Up to
    // 1.3 a later version accepts everything an earlier one did, so the application's
    // module is declared the wrapper's version.
    std::vector<uint32_t> app_words = app.serialize();
    if (wrapper_words.size() > 1 && app_words.size() > 1 && app_words[1] < wrapper_words[1]) {
      if (wrapper_words[1] > 0x00010300u) {
        *message = "error: the wrapper's SPIR-V version is newer than the application module's beyond 1.3";
        return false;
      }
      app_words[1] = wrapper_words[1];
    }
    return link_spirv({wrapper_words, app_words}, out, message);
  }
};

TranslationResult ShaderTranslator::translate_vertex(const VertexRequest& request) {
  std::ostringstream key;
  key << source_key(request.source, "vs") << "set" << request.layer_set << ';';
  for (const auto& b : request.input.bindings) key << 'b' << b.binding << ',' << b.stride << ',' << b.inputRate << ';';
  for (const auto& a : request.input.attributes)
    key << 'a' << a.location << ',' << a.binding << ',' << a.format << ',' << a.offset << ';';
  if (auto cached = lookup(key.str())) return *cached;
  TranslationResult result;
  SpirvModule module;
  if (!prepare_module(request.source, spv::ExecutionModel::Vertex, &module, &result.interface, &result.message)) {
    store(key.str(), result);
    return result;
  }
  VertexWrapper wrapper;
  if (!generate_vertex_wrapper(result.interface, request.input, request.layer_set, &wrapper, &result.message)) {
    store(key.str(), result);
    return result;
  }
  WrapperLinkage linkage;
  linkage.imported_variables = wrapper.imported_variables;
  linkage.imported_functions = {kEntryLinkName};
  if (!TranslatorInternals::link_with_wrapper(*this, module, result.interface.spirv_version, wrapper.glsl, linkage,
                                              &result.spirv, &result.message)) {
    result.spirv.clear();
    return result;  // not cached: an internal failure should stay visible
  }
  result.vertex_layout = wrapper.layout;
  result.ok = true;
  store(key.str(), result);
  return result;
}

TranslationResult ShaderTranslator::translate_fragment(const FragmentRequest& request) {
  std::ostringstream key;
  key << source_key(request.source, "fs") << "set" << request.options.layer_set << ";q"
      << int(request.options.quad_operations) << ";t" << request.options.count_texel_requests << ";a"
      << int(request.options.anisotropic_samplers);
  for (const SamplerState& s : request.options.samplers)
    key << ";s" << s.set << '.' << s.binding << (s.mip_nearest ? 'n' : 'l') << s.mip_lod_bias << ',' << s.min_lod << ','
        << s.max_lod;
  if (auto cached = lookup(key.str())) return *cached;
  TranslationResult result;
  SpirvModule module;
  if (!prepare_module(request.source, spv::ExecutionModel::Fragment, &module, &result.interface, &result.message)) {
    store(key.str(), result);
    return result;
  }
  FragmentHelperUse helpers;
  if (!rewrite_fragment_operations(module, request.options, &helpers, &result.message)) {
    store(key.str(), result);
    return result;
  }
  FragmentWrapper wrapper;
  if (!generate_fragment_wrapper(result.interface, helpers, request.options, &wrapper, &result.message)) {
    store(key.str(), result);
    return result;
  }
  WrapperLinkage linkage;
  linkage.imported_variables = wrapper.imported_variables;
  linkage.imported_functions = {kEntryLinkName};
  linkage.exported_functions = wrapper.exported_functions;
  if (!TranslatorInternals::link_with_wrapper(*this, module, result.interface.spirv_version, wrapper.glsl, linkage,
                                              &result.spirv, &result.message)) {
    result.spirv.clear();
    return result;
  }
  result.fragment_layout = wrapper.layout;
  result.ok = true;
  store(key.str(), result);
  return result;
}

}  // namespace pom::shader
