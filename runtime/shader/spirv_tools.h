// The translator's use of SPIRV-Tools' public API and of glslang: validation (spirv-val),
// freezing specialization constants, linking the rewritten app module with its wrapper,
// and compiling generated GLSL wrappers. glslang is initialised once per process.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace pom::shader {

using SpirvWords = std::vector<uint32_t>;

// spirv-val for a Vulkan 1.3 environment; returns "" when valid, else the messages.
std::string validate_spirv(const SpirvWords& words);

// Sets the pipeline's values for specialization constants (SpecId -> value bits) and
// freezes all of them into plain constants, folding spec-constant operations. Also
// flattens decoration groups so the rewriter only sees OpDecorate/OpMemberDecorate.
bool freeze_specialization(const SpirvWords& in, const std::unordered_map<uint32_t, std::vector<uint32_t>>& values,
                           SpirvWords* out, std::string* error);

// Links the modules (SPIRV-Tools linker, executable output: linkage removed).
bool link_spirv(const std::vector<SpirvWords>& modules, SpirvWords* out, std::string* error);

// Compiles GLSL compute source to SPIR-V of the given version (0x00010300 = 1.3),
// keeping uncalled functions (the wrapper exports helpers the app module imports).
bool compile_glsl_compute(const std::string& source, uint32_t spirv_version, SpirvWords* out, std::string* log);

// Same for any of the stages the tests need (they build native reference pipelines).
enum class GlslStage { vertex, fragment, compute };
bool compile_glsl(const std::string& source, GlslStage stage, uint32_t spirv_version, SpirvWords* out,
                  std::string* log);

// Initialises glslang for this process (idempotent, thread-safe); compile calls it too.
void initialize_glslang();

}  // namespace pom::shader
