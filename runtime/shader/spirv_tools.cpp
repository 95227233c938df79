// SPIRV-Tools and glslang glue for the translator (see spirv_tools.h).
#include "shader/spirv_tools.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/linker.hpp>
#include <spirv-tools/optimizer.hpp>

#include <mutex>

namespace pom::shader {
namespace {

constexpr spv_target_env kTargetEnv = SPV_ENV_VULKAN_1_3;

struct MessageCollector {
  std::string text;
  spvtools::MessageConsumer consumer() {
    return [this](spv_message_level_t, const char*, const spv_position_t& position, const char* message) {
      text += "[word " + std::to_string(position.index) + "] " + message + "\n";
    };
  }
};

}  // namespace

std::string validate_spirv(const SpirvWords& words) {
  spvtools::SpirvTools tools(kTargetEnv);
  MessageCollector messages;
  tools.SetMessageConsumer(messages.consumer());
  spvtools::ValidatorOptions options;
  if (tools.Validate(words.data(), words.size(), options)) return "";
  return messages.text.empty() ? "invalid SPIR-V" : messages.text;
}

bool freeze_specialization(const SpirvWords& in, const std::unordered_map<uint32_t, std::vector<uint32_t>>& values,
                           SpirvWords* out, std::string* error) {
  spvtools::Optimizer optimizer(kTargetEnv);
  MessageCollector messages;
  optimizer.SetMessageConsumer(messages.consumer());
  optimizer.RegisterPass(spvtools::CreateFlattenDecorationPass());
  if (!values.empty()) optimizer.RegisterPass(spvtools::CreateSetSpecConstantDefaultValuePass(values));
  optimizer.RegisterPass(spvtools::CreateFreezeSpecConstantValuePass());
  optimizer.RegisterPass(spvtools::CreateFoldSpecConstantOpAndCompositePass());
  spvtools::OptimizerOptions options;
  options.set_run_validator(false);
  if (!optimizer.Run(in.data(), in.size(), out, options)) {
    *error = "error: specialization failed: " + messages.text;
    return false;
  }
  return true;
}

bool link_spirv(const std::vector<SpirvWords>& modules, SpirvWords* out, std::string* error) {
  spvtools::Context context(kTargetEnv);
  MessageCollector messages;
  context.SetMessageConsumer(messages.consumer());
  spvtools::LinkerOptions options;
  if (spvtools::Link(context, modules, out, options) != SPV_SUCCESS) {
    *error = "error: link failed: " + messages.text;
    return false;
  }
  return true;
}

// glslang is linked into this library, and so are its process-wide symbol tables: they are
// released when the library is unloaded. The Vulkan loader unloads a layer at every
// vkDestroyInstance and loads it again at the next vkCreateInstance, which initializes
// glslang anew; without FinalizeProcess each instance leaked its tables (12 MB).
struct GlslangProcess {
  std::once_flag once;
  bool initialized = false;
  ~GlslangProcess() {
    if (initialized) glslang::FinalizeProcess();
  }
};

void initialize_glslang() {
  static GlslangProcess process;
  std::call_once(process.once, [] {
    glslang::InitializeProcess();
    process.initialized = true;
  });
}

bool compile_glsl_compute(const std::string& source, uint32_t spirv_version, SpirvWords* out, std::string* log) {
  return compile_glsl(source, GlslStage::compute, spirv_version, out, log);
}

bool compile_glsl(const std::string& source, GlslStage stage, uint32_t spirv_version, SpirvWords* out,
                  std::string* log) {
  initialize_glslang();
  const EShLanguage language = stage == GlslStage::vertex     ? EShLangVertex
                               : stage == GlslStage::fragment ? EShLangFragment
                                                              : EShLangCompute;
  glslang::TShader shader(language);
  const char* text = source.c_str();
  shader.setStrings(&text, 1);
  shader.setEnvInput(glslang::EShSourceGlsl, language, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
  uint32_t minor = (spirv_version >> 8) & 0xffu;
  if (minor < 3) minor = 3;  // quad subgroup operations need SPIR-V 1.3
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetLanguageVersion((1u << 16) | (minor << 8)));
  const EShMessages messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules | EShMsgKeepUncalled);
  if (!shader.parse(GetDefaultResources(), 450, false, messages)) {
    *log = std::string(shader.getInfoLog()) + shader.getInfoDebugLog();
    return false;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    *log = program.getInfoLog();
    return false;
  }
  glslang::SpvOptions options;
  options.disableOptimizer = true;
  options.validate = false;
  out->clear();
  glslang::GlslangToSpv(*program.getIntermediate(language), *out, &options);
  return true;
}

}  // namespace pom::shader
