// The interface rewriter: turns one entry point of an application's vertex or fragment
// module into a library the compute wrapper links against. Instructions are kept verbatim;
// only the interface changes:
//   - every Input/Output variable becomes a Private global (its pointer types too), loses
//     its interface decorations (Location, Component, BuiltIn, interpolation, Xfb, Block on
//     its struct) and is exported under a link name ("pom_io<k>");
//   - the entry point and its execution modes are removed and the entry function is
//     exported as "pom_entry" (void(void));
//   - the module gains the Linkage capability.
// What it removed is described in the returned ShaderInterface. Anything it cannot model
// is refused with a reason starting "unsupported: ".
#pragma once

#include <string>
#include <vector>

#include "shader/shader_interface.h"
#include "shader/spirv_module.h"

namespace pom::shader {

inline constexpr const char* kEntryLinkName = "pom_entry";

struct RewriteOutcome {
  bool ok = false;
  std::string message;  // "unsupported: ..." or "error: ..." when !ok
  ShaderInterface interface;
};

// Rewrites `module` in place for the entry point `entry_name` of `stage`.
RewriteOutcome rewrite_interface(SpirvModule& module, spv::ExecutionModel stage, const std::string& entry_name);

// GLSL spelling of a SPIR-V type for the wrapper: base type and array suffix; struct
// declarations it needs are appended to `structs` (each once). False if not expressible.
bool glsl_type_of(const SpirvModule& module, uint32_t type_id, std::string* base, std::string* suffix,
                  std::string* structs, std::vector<uint32_t>* declared_structs, std::string* why);

}  // namespace pom::shader
