// Glue between a compiled GLSL wrapper and the rewritten application module: the wrapper
// declares the app's interface variables as ordinary globals and the app's entry point as
// an empty stub; this marks those as imports (stub bodies removed) and marks the wrapper's
// helper functions as exports, so that the SPIRV-Tools linker joins the two modules.
#pragma once

#include <string>
#include <vector>

#include "shader/spirv_module.h"

namespace pom::shader {

struct WrapperLinkage {
  std::vector<std::string> imported_variables;  // GLSL global names, e.g. "pom_io3"
  std::vector<std::string> imported_functions;  // GLSL function names, e.g. "pom_entry"
  std::vector<std::string> exported_functions;  // helpers the app module imports
};

bool apply_wrapper_linkage(SpirvModule& wrapper, const WrapperLinkage& linkage, std::string* error);

}  // namespace pom::shader
