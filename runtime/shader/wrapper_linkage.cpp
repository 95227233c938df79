// Marks imports and exports in a glslang-compiled wrapper (see wrapper_linkage.h).
#include "shader/wrapper_linkage.h"

#include <algorithm>
#include <map>

namespace pom::shader {
namespace {

void add_linkage(SpirvModule& module, uint32_t id, const std::string& name, spv::LinkageType type) {
  std::vector<uint32_t> literals = encode_string(name);
  literals.push_back(uint32_t(type));
  module.add_decoration(id, spv::Decoration::LinkageAttributes, literals);
}

}  // namespace

bool apply_wrapper_linkage(SpirvModule& wrapper, const WrapperLinkage& linkage, std::string* error) {
  // glslang names a function "name(" followed by its mangled parameter list.
  std::map<std::string, uint32_t> variables, functions;
  for (const Instruction& inst : wrapper.instructions()) {
    if (inst.opcode != spv::Op::OpName) continue;
    std::string name = decode_string(inst.operands, 1);
    size_t paren = name.find('(');
    if (paren == std::string::npos)
      variables[name] = inst.operands[0];
    else
      functions[name.substr(0, paren)] = inst.operands[0];
  }
  for (const std::string& name : linkage.imported_variables) {
    auto it = variables.find(name);
    if (it == variables.end()) continue;  // unused by the wrapper: glslang dropped it
    add_linkage(wrapper, it->second, name, spv::LinkageType::Import);
  }
  std::vector<uint32_t> stubs;
  for (const std::string& name : linkage.imported_functions) {
    auto it = functions.find(name);
    if (it == functions.end()) {
      *error = "error: wrapper lacks the stub " + name;
      return false;
    }
    add_linkage(wrapper, it->second, name, spv::LinkageType::Import);
    stubs.push_back(it->second);
  }
  for (const std::string& name : linkage.exported_functions) {
    auto it = functions.find(name);
    if (it == functions.end()) {
      *error = "error: wrapper lacks the helper " + name;
      return false;
    }
    add_linkage(wrapper, it->second, name, spv::LinkageType::Export);
  }
  // Strip the stubs' bodies: keep OpFunction, parameters and OpFunctionEnd.
  std::vector<Instruction> kept;
  bool in_stub = false;
  for (Instruction& inst : wrapper.instructions()) {
    if (inst.opcode == spv::Op::OpFunction)
      in_stub = std::find(stubs.begin(), stubs.end(), inst.operands[1]) != stubs.end();
    bool body = in_stub && inst.opcode != spv::Op::OpFunction && inst.opcode != spv::Op::OpFunctionParameter &&
                inst.opcode != spv::Op::OpFunctionEnd;
    if (inst.opcode == spv::Op::OpFunctionEnd) in_stub = false;
    if (!body) kept.push_back(std::move(inst));
  }
  wrapper.instructions() = std::move(kept);
  wrapper.invalidate();
  wrapper.add_capability(spv::Capability::Linkage);
  return true;
}

}  // namespace pom::shader
