// What the translator learns about a shader stage's interface while rewriting it: every
// Input/Output variable (now a Private global exported under a link name), its GLSL
// spelling for the generated wrapper, the builtins it carries and, for Location-based
// variables, the flattened list of (location, component, count, scalar kind) leaves the
// wrapper fills or reads. Also the stage's execution modes that matter to the layer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shader/spirv_module.h"

namespace pom::shader {

enum class ScalarKind : uint8_t { f32, i32, u32, f64, boolean, other };
enum class Interpolation : uint8_t { smooth, flat, noperspective };

// One scalar-or-vector piece of a Location-based variable.
struct InterfaceLeaf {
  std::string access;  // GLSL suffix from the variable: "", ".m1", "[2]", "[1][0]"
  uint32_t location = 0;
  uint32_t component = 0;
  uint32_t count = 1;  // vector components, 1..4
  ScalarKind kind = ScalarKind::f32;
  Interpolation interpolation = Interpolation::smooth;
  bool centroid_or_sample = false;  // treated as the pixel centre (DESIGN.md section 4)
  uint32_t index = 0;  // fragment output Index: 1 is the second source of dual-source blending
};

// A builtin carried by the variable itself or by one member of its block.
struct InterfaceBuiltin {
  spv::BuiltIn builtin = spv::BuiltIn::Max;
  std::string access;       // GLSL suffix from the variable ("" or ".m<k>")
  uint32_t array_size = 0;  // ClipDistance/CullDistance/SampleMask element count
  bool used = true;         // false: a block member the shader never accesses
};

struct InterfaceVariable {
  uint32_t id = 0;
  bool is_input = true;
  std::string link_name;    // the Export name in the rewritten module
  std::string glsl_type;    // e.g. "vec4", "pom_struct_12"
  std::string glsl_suffix;  // array dimensions, e.g. "[3]"
  std::vector<InterfaceBuiltin> builtins;
  std::vector<InterfaceLeaf> leaves;
};

// What a wrapper's GLSL declares to be compiled with the Vulkan memory model.
inline constexpr const char* kVulkanMemoryModelGlsl =
    "#extension GL_KHR_memory_scope_semantics : require\n#pragma use_vulkan_memory_model\n";

struct ShaderInterface {
  spv::ExecutionModel stage = spv::ExecutionModel::Max;
  uint32_t spirv_version = 0x00010000;
  std::vector<InterfaceVariable> variables;
  std::string glsl_structs;  // struct declarations the wrapper needs, in dependency order
  bool early_fragment_tests = false;
  bool depth_replacing = false;
  bool origin_lower_left = false;
  bool pixel_center_integer = false;
  // OpMemoryModel Vulkan (zink's modules): the wrappers are compiled with the same model,
  // as the linker requires one memory model for all modules.
  bool vulkan_memory_model = false;

  // Helpers for wrapper generation and the layer.
  const InterfaceVariable* find_builtin(spv::BuiltIn builtin, bool is_input, const InterfaceBuiltin** which) const;
  // All Location leaves of inputs or outputs, over every variable, with the variable.
  struct LeafRef {
    const InterfaceVariable* variable;
    const InterfaceLeaf* leaf;
  };
  std::vector<LeafRef> leaves(bool inputs) const;
};

}  // namespace pom::shader
