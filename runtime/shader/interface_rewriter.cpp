// Interface rewriting and reflection (see interface_rewriter.h).
#include "shader/interface_rewriter.h"

#include <algorithm>
#include <set>

namespace pom::shader {
namespace {

using spv::Op;

bool is_interface_decoration(spv::Decoration d) {
  switch (d) {
    case spv::Decoration::Location:
    case spv::Decoration::Component:
    case spv::Decoration::BuiltIn:
    case spv::Decoration::Flat:
    case spv::Decoration::NoPerspective:
    case spv::Decoration::Centroid:
    case spv::Decoration::Sample:
    case spv::Decoration::Invariant:
    case spv::Decoration::Index:
    case spv::Decoration::Patch:
    case spv::Decoration::XfbBuffer:
    case spv::Decoration::XfbStride:
    case spv::Decoration::Offset:
    case spv::Decoration::Stream:
    case spv::Decoration::Block:
    case spv::Decoration::PerPrimitiveNV:
    case spv::Decoration::PerVertexKHR:
    // mediump (GLSL ES) interface variables: the wrapper declares the globals without it,
    // and the linker takes the mismatch for an error; lavapipe computes them in 32 bits
    // either way (it lowers no mediump to 16 bits).
    case spv::Decoration::RelaxedPrecision: return true;
    default: return false;
  }
}

const char* builtin_name(spv::BuiltIn b) {
  switch (b) {
    case spv::BuiltIn::Position: return "Position";
    case spv::BuiltIn::PointSize: return "PointSize";
    case spv::BuiltIn::ClipDistance: return "ClipDistance";
    case spv::BuiltIn::CullDistance: return "CullDistance";
    case spv::BuiltIn::VertexIndex: return "VertexIndex";
    case spv::BuiltIn::InstanceIndex: return "InstanceIndex";
    case spv::BuiltIn::BaseVertex: return "BaseVertex";
    case spv::BuiltIn::BaseInstance: return "BaseInstance";
    case spv::BuiltIn::DrawIndex: return "DrawIndex";
    case spv::BuiltIn::FragCoord: return "FragCoord";
    case spv::BuiltIn::FrontFacing: return "FrontFacing";
    case spv::BuiltIn::PrimitiveId: return "PrimitiveId";
    case spv::BuiltIn::HelperInvocation: return "HelperInvocation";
    case spv::BuiltIn::PointCoord: return "PointCoord";
    case spv::BuiltIn::FragDepth: return "FragDepth";
    case spv::BuiltIn::SampleMask: return "SampleMask";
    case spv::BuiltIn::SampleId: return "SampleId";
    case spv::BuiltIn::SamplePosition: return "SamplePosition";
    case spv::BuiltIn::Layer: return "Layer";
    case spv::BuiltIn::ViewportIndex: return "ViewportIndex";
    case spv::BuiltIn::ViewIndex: return "ViewIndex";
    case spv::BuiltIn::FragStencilRefEXT: return "FragStencilRefEXT";
    case spv::BuiltIn::VertexId: return "VertexId";
    case spv::BuiltIn::InstanceId: return "InstanceId";
    default: return nullptr;
  }
}

// Builtins the wrappers know how to provide (inputs) or consume (outputs).
bool builtin_supported(spv::ExecutionModel stage, bool is_input, spv::BuiltIn b) {
  using B = spv::BuiltIn;
  if (stage == spv::ExecutionModel::Vertex) {
    if (is_input)
      return b == B::VertexIndex || b == B::InstanceIndex || b == B::BaseVertex || b == B::BaseInstance ||
             b == B::DrawIndex;
    return b == B::Position || b == B::PointSize || b == B::ClipDistance || b == B::CullDistance ||
           b == B::ViewportIndex;
  }
  if (is_input)
    return b == B::FragCoord || b == B::FrontFacing || b == B::PrimitiveId || b == B::HelperInvocation ||
           b == B::PointCoord;
  return b == B::FragDepth || b == B::SampleMask;
}

std::string builtin_label(spv::BuiltIn b) {
  const char* name = builtin_name(b);
  return name ? name : "#" + std::to_string(uint32_t(b));
}

uint32_t constant_value(const SpirvModule& module, uint32_t id, bool* ok) {
  const Instruction* c = module.definition(id);
  if (!c || c->opcode != Op::OpConstant) {
    *ok = false;
    return 0;
  }
  return c->operands[2];
}

ScalarKind scalar_kind(const Instruction& type) {
  if (type.opcode == Op::OpTypeFloat) return type.operands[1] == 32 ? ScalarKind::f32 : type.operands[1] == 64 ? ScalarKind::f64 : ScalarKind::other;
  if (type.opcode == Op::OpTypeInt && type.operands[1] == 32) return type.operands[2] ? ScalarKind::i32 : ScalarKind::u32;
  if (type.opcode == Op::OpTypeBool) return ScalarKind::boolean;
  return ScalarKind::other;
}

// Flattens a Location-based variable into its leaves (SPIR-V spec 2.16.2.x location rules).
bool flatten_leaves(const SpirvModule& module, uint32_t type_id, const std::string& access, uint32_t* location,
                    uint32_t component, Interpolation interp, bool centroid, std::vector<InterfaceLeaf>* out,
                    std::string* why) {
  const Instruction* type = module.definition(type_id);
  if (!type) {
    *why = "error: unknown type id";
    return false;
  }
  switch (type->opcode) {
    case Op::OpTypeFloat:
    case Op::OpTypeInt:
    case Op::OpTypeVector: {
      const Instruction* scalar = type->opcode == Op::OpTypeVector ? module.definition(type->operands[1]) : type;
      uint32_t count = type->opcode == Op::OpTypeVector ? type->operands[2] : 1;
      ScalarKind kind = scalar_kind(*scalar);
      if (kind == ScalarKind::other || kind == ScalarKind::boolean) {
        *why = "unsupported: 8/16-bit or boolean interface variables";
        return false;
      }
      if (kind == ScalarKind::f64) {
        *why = "unsupported: 64-bit interface variables";
        return false;
      }
      InterfaceLeaf leaf;
      leaf.access = access;
      leaf.location = *location;
      leaf.component = component;
      leaf.count = count;
      leaf.kind = kind;
      leaf.interpolation = interp;
      leaf.centroid_or_sample = centroid;
      out->push_back(leaf);
      *location += 1;
      return true;
    }
    case Op::OpTypeMatrix: {
      uint32_t columns = type->operands[2];
      for (uint32_t c = 0; c < columns; ++c)
        if (!flatten_leaves(module, type->operands[1], access + "[" + std::to_string(c) + "]", location, 0, interp,
                            centroid, out, why))
          return false;
      return true;
    }
    case Op::OpTypeArray: {
      bool ok = true;
      uint32_t length = constant_value(module, type->operands[2], &ok);
      if (!ok) {
        *why = "unsupported: interface array with a non-constant length";
        return false;
      }
      for (uint32_t e = 0; e < length; ++e)
        if (!flatten_leaves(module, type->operands[1], access + "[" + std::to_string(e) + "]", location, component,
                            interp, centroid, out, why))
          return false;
      return true;
    }
    case Op::OpTypeStruct: {
      for (uint32_t m = 0; m + 1 < type->operands.size(); ++m) {
        uint32_t member_location = 0;
        if (module.has_member_decoration(type_id, m, spv::Decoration::Location, &member_location))
          *location = member_location;
        Interpolation member_interp = interp;
        if (module.has_member_decoration(type_id, m, spv::Decoration::Flat)) member_interp = Interpolation::flat;
        if (module.has_member_decoration(type_id, m, spv::Decoration::NoPerspective))
          member_interp = Interpolation::noperspective;
        bool member_centroid = centroid || module.has_member_decoration(type_id, m, spv::Decoration::Centroid) ||
                               module.has_member_decoration(type_id, m, spv::Decoration::Sample);
        if (!flatten_leaves(module, type->operands[m + 1], access + ".m" + std::to_string(m), location, 0,
                            member_interp, member_centroid, out, why))
          return false;
      }
      return true;
    }
    default: *why = "unsupported: interface variable of this type"; return false;
  }
}

}  // namespace

bool glsl_type_of(const SpirvModule& module, uint32_t type_id, std::string* base, std::string* suffix,
                  std::string* structs, std::vector<uint32_t>* declared_structs, std::string* why) {
  const Instruction* type = module.definition(type_id);
  if (!type) {
    *why = "error: unknown type id";
    return false;
  }
  auto scalar_prefix = [&](const Instruction& scalar, std::string* prefix, std::string* name) {
    switch (scalar_kind(scalar)) {
      case ScalarKind::f32: *prefix = ""; *name = "float"; return true;
      case ScalarKind::i32: *prefix = "i"; *name = "int"; return true;
      case ScalarKind::u32: *prefix = "u"; *name = "uint"; return true;
      case ScalarKind::f64: *prefix = "d"; *name = "double"; return true;
      case ScalarKind::boolean: *prefix = "b"; *name = "bool"; return true;
      default: *why = "unsupported: 8/16-bit types in the interface"; return false;
    }
  };
  std::string prefix, name;
  switch (type->opcode) {
    case Op::OpTypeFloat:
    case Op::OpTypeInt:
    case Op::OpTypeBool:
      if (!scalar_prefix(*type, &prefix, &name)) return false;
      *base = name;
      *suffix = "";
      return true;
    case Op::OpTypeVector:
      if (!scalar_prefix(*module.definition(type->operands[1]), &prefix, &name)) return false;
      *base = prefix + "vec" + std::to_string(type->operands[2]);
      *suffix = "";
      return true;
    case Op::OpTypeMatrix: {
      const Instruction* column = module.definition(type->operands[1]);
      if (!scalar_prefix(*module.definition(column->operands[1]), &prefix, &name)) return false;
      if (prefix != "" && prefix != "d") {
        *why = "unsupported: non-float matrix";
        return false;
      }
      *base = prefix + "mat" + std::to_string(type->operands[2]) + "x" + std::to_string(column->operands[2]);
      *suffix = "";
      return true;
    }
    case Op::OpTypeArray: {
      bool ok = true;
      uint32_t length = constant_value(module, type->operands[2], &ok);
      if (!ok) {
        *why = "unsupported: array with a specialization-constant length";
        return false;
      }
      std::string inner_suffix;
      if (!glsl_type_of(module, type->operands[1], base, &inner_suffix, structs, declared_structs, why)) return false;
      *suffix = "[" + std::to_string(length) + "]" + inner_suffix;
      return true;
    }
    case Op::OpTypeStruct: {
      std::string struct_name = "pom_s" + std::to_string(type_id);
      if (std::find(declared_structs->begin(), declared_structs->end(), type_id) == declared_structs->end()) {
        std::string body = "struct " + struct_name + " {\n";
        for (size_t m = 1; m < type->operands.size(); ++m) {
          std::string member_base, member_suffix;
          if (!glsl_type_of(module, type->operands[m], &member_base, &member_suffix, structs, declared_structs, why))
            return false;
          body += "  " + member_base + " m" + std::to_string(m - 1) + member_suffix + ";\n";
        }
        body += "};\n";
        *structs += body;
        declared_structs->push_back(type_id);
      }
      *base = struct_name;
      *suffix = "";
      return true;
    }
    default: *why = "unsupported: interface variable of an opaque or runtime-sized type"; return false;
  }
}

const InterfaceVariable* ShaderInterface::find_builtin(spv::BuiltIn builtin, bool is_input,
                                                       const InterfaceBuiltin** which) const {
  for (const InterfaceVariable& v : variables) {
    if (v.is_input != is_input) continue;
    for (const InterfaceBuiltin& b : v.builtins)
      if (b.builtin == builtin) {
        if (which) *which = &b;
        return &v;
      }
  }
  return nullptr;
}

std::vector<ShaderInterface::LeafRef> ShaderInterface::leaves(bool inputs) const {
  std::vector<LeafRef> out;
  for (const InterfaceVariable& v : variables)
    if (v.is_input == inputs)
      for (const InterfaceLeaf& leaf : v.leaves) out.push_back({&v, &leaf});
  return out;
}

namespace {

bool is_layout_decoration(spv::Decoration d) {
  return d == spv::Decoration::ArrayStride || d == spv::Decoration::MatrixStride || d == spv::Decoration::Offset;
}

// `type` and the array element, matrix column and struct member types inside it.
void collect_nested_types(const SpirvModule& module, uint32_t type, std::set<uint32_t>* out) {
  if (!out->insert(type).second) return;
  const Instruction* t = module.definition(type);
  if (!t) return;
  switch (t->opcode) {
    case Op::OpTypeArray:
    case Op::OpTypeRuntimeArray:
    case Op::OpTypeMatrix: collect_nested_types(module, t->operands[1], out); break;
    case Op::OpTypeStruct:
      for (size_t m = 1; m < t->operands.size(); ++m) collect_nested_types(module, t->operands[m], out);
      break;
    default: break;
  }
}

// The types inside variables of the explicitly laid-out storage classes.
std::set<uint32_t> layout_types(const SpirvModule& module) {
  std::set<uint32_t> out;
  for (const Instruction& inst : module.instructions()) {
    if (inst.opcode != Op::OpTypePointer) continue;
    switch (spv::StorageClass(inst.operands[1])) {
      case spv::StorageClass::Uniform:
      case spv::StorageClass::StorageBuffer:
      case spv::StorageClass::PushConstant:
      case spv::StorageClass::PhysicalStorageBuffer: collect_nested_types(module, inst.operands[2], &out); break;
      default: break;
    }
  }
  return out;
}

bool has_layout_decoration(const SpirvModule& module, uint32_t type) {
  for (const Instruction& inst : module.instructions()) {
    if (inst.opcode == Op::OpDecorate && inst.operands[0] == type &&
        is_layout_decoration(spv::Decoration(inst.operands[1])))
      return true;
    if (inst.opcode == Op::OpMemberDecorate && inst.operands[0] == type &&
        is_layout_decoration(spv::Decoration(inst.operands[2])))
      return true;
  }
  return false;
}

}  // namespace

RewriteOutcome rewrite_interface(SpirvModule& module, spv::ExecutionModel stage, const std::string& entry_name) {
  RewriteOutcome outcome;
  ShaderInterface& iface = outcome.interface;
  iface.stage = stage;
  iface.spirv_version = module.version();
  auto fail = [&](const std::string& message) {
    outcome.ok = false;
    outcome.message = message;
    return outcome;
  };
  if (stage != spv::ExecutionModel::Vertex && stage != spv::ExecutionModel::Fragment)
    return fail("unsupported: only vertex and fragment stages are translated (geometry, tessellation, mesh and "
                "other stages fall back to the driver)");

  // Capabilities that change the execution model in ways the wrappers do not reproduce.
  for (const Instruction& inst : module.instructions()) {
    if (inst.opcode != Op::OpCapability) continue;
    switch (spv::Capability(inst.operands[0])) {
      case spv::Capability::SampleRateShading: return fail("unsupported: per-sample shading (SampleRateShading)");
      case spv::Capability::Geometry:
        // A fragment shader declares it only to read gl_PrimitiveID, which the wrapper feeds.
        if (stage == spv::ExecutionModel::Fragment) break;
        return fail("unsupported: geometry or tessellation capability");
      case spv::Capability::Tessellation: return fail("unsupported: geometry or tessellation capability");
      case spv::Capability::InputAttachment:
        // Fragment shaders: fetched from layer bindings (fragment_input_attachments.h).
        if (stage == spv::ExecutionModel::Fragment) break;
        return fail("unsupported: input attachments outside a fragment shader");
      case spv::Capability::MultiView: return fail("unsupported: multiview (ViewIndex)");
      case spv::Capability::Kernel:
      case spv::Capability::Addresses: return fail("unsupported: OpenCL kernel capabilities");
      default: break;
    }
  }

  for (const Instruction& inst : module.instructions())
    if (inst.opcode == Op::OpMemoryModel && inst.operands.size() >= 2)
      iface.vulkan_memory_model = spv::MemoryModel(inst.operands[1]) == spv::MemoryModel::Vulkan;

  // The entry point.
  uint32_t entry_function = 0;
  std::set<uint32_t> interface_ids;
  for (const Instruction& inst : module.instructions()) {
    if (inst.opcode != Op::OpEntryPoint || spv::ExecutionModel(inst.operands[0]) != stage) continue;
    size_t used = 0;
    if (decode_string(inst.operands, 2, &used) != entry_name) continue;
    entry_function = inst.operands[1];
    for (size_t i = 2 + used; i < inst.operands.size(); ++i) interface_ids.insert(inst.operands[i]);
  }
  if (!entry_function) return fail("error: no entry point '" + entry_name + "' for this stage");

  for (const Instruction& inst : module.instructions()) {
    if ((inst.opcode != Op::OpExecutionMode && inst.opcode != Op::OpExecutionModeId) || inst.operands[0] != entry_function)
      continue;
    switch (spv::ExecutionMode(inst.operands[1])) {
      case spv::ExecutionMode::EarlyFragmentTests: iface.early_fragment_tests = true; break;
      case spv::ExecutionMode::DepthReplacing: iface.depth_replacing = true; break;
      case spv::ExecutionMode::OriginLowerLeft: iface.origin_lower_left = true; break;
      case spv::ExecutionMode::PixelCenterInteger: iface.pixel_center_integer = true; break;
      case spv::ExecutionMode::StencilRefReplacingEXT: return fail("unsupported: stencil reference export");
      case spv::ExecutionMode::PostDepthCoverage: return fail("unsupported: PostDepthCoverage");
      default: break;
    }
  }
  if (iface.origin_lower_left) return fail("unsupported: OriginLowerLeft (not valid in Vulkan)");
  if (iface.pixel_center_integer) return fail("unsupported: PixelCenterInteger (not valid in Vulkan)");

  // Interface variables of this entry point, in declaration order.
  std::vector<uint32_t> io_pointer_types;
  std::set<uint32_t> interface_structs;
  std::vector<uint32_t> declared_structs;
  for (Instruction& inst : module.instructions()) {
    if (inst.opcode == Op::OpFunction) break;
    if (inst.opcode != Op::OpVariable) continue;
    spv::StorageClass storage = spv::StorageClass(inst.operands[2]);
    if (storage != spv::StorageClass::Input && storage != spv::StorageClass::Output) continue;
    uint32_t id = inst.operands[1];
    if (!interface_ids.count(id)) continue;
    const Instruction* pointer = module.definition(inst.operands[0]);
    uint32_t pointee = pointer->operands[2];

    InterfaceVariable var;
    var.id = id;
    var.is_input = storage == spv::StorageClass::Input;
    var.link_name = "pom_io" + std::to_string(iface.variables.size());
    std::string why;
    if (!glsl_type_of(module, pointee, &var.glsl_type, &var.glsl_suffix, &iface.glsl_structs, &declared_structs, &why))
      return fail(why);

    // Builtins on the variable, or on members of its (possibly arrayed) struct.
    uint32_t value = 0;
    uint32_t element_type = pointee;
    const Instruction* element = module.definition(element_type);
    uint32_t array_size = 0;
    if (element->opcode == Op::OpTypeArray) {
      bool ok = true;
      array_size = constant_value(module, element->operands[2], &ok);
    }
    if (module.has_decoration(id, spv::Decoration::BuiltIn, &value)) {
      var.builtins.push_back({spv::BuiltIn(value), "", array_size});
    } else if (element->opcode == Op::OpTypeStruct &&
               module.has_member_decoration(element_type, 0, spv::Decoration::BuiltIn)) {
      interface_structs.insert(element_type);
      for (uint32_t m = 0; m + 1 < element->operands.size(); ++m) {
        if (!module.has_member_decoration(element_type, m, spv::Decoration::BuiltIn, &value)) continue;
        const Instruction* member_type = module.definition(element->operands[m + 1]);
        uint32_t member_size = 0;
        if (member_type->opcode == Op::OpTypeArray) {
          bool ok = true;
          member_size = constant_value(module, member_type->operands[2], &ok);
        }
        var.builtins.push_back({spv::BuiltIn(value), ".m" + std::to_string(m), member_size, false});
      }
      // glslang declares every gl_PerVertex member; only the accessed ones count.
      for (const Instruction& use : module.instructions()) {
        bool chain = use.opcode == Op::OpAccessChain || use.opcode == Op::OpInBoundsAccessChain;
        bool whole = (use.opcode == Op::OpLoad && use.operands[2] == id) ||
                     (use.opcode == Op::OpStore && use.operands[0] == id) ||
                     (use.opcode == Op::OpCopyMemory && (use.operands[0] == id || use.operands[1] == id));
        if (whole)
          for (InterfaceBuiltin& b : var.builtins) b.used = true;
        if (!chain || use.operands[2] != id || use.operands.size() < 4) continue;
        bool ok = true;
        uint32_t member = constant_value(module, use.operands[3], &ok);
        for (InterfaceBuiltin& b : var.builtins)
          if (ok && b.access == ".m" + std::to_string(member)) b.used = true;
      }
    } else {
      uint32_t location = 0, component = 0;
      if (!module.has_decoration(id, spv::Decoration::Location, &location) && element->opcode != Op::OpTypeStruct)
        return fail("error: interface variable without Location or BuiltIn");
      module.has_decoration(id, spv::Decoration::Component, &component);
      Interpolation interp = module.has_decoration(id, spv::Decoration::Flat)            ? Interpolation::flat
                             : module.has_decoration(id, spv::Decoration::NoPerspective) ? Interpolation::noperspective
                                                                                          : Interpolation::smooth;
      bool centroid = module.has_decoration(id, spv::Decoration::Centroid) ||
                      module.has_decoration(id, spv::Decoration::Sample);
      if (element->opcode == Op::OpTypeStruct) interface_structs.insert(element_type);
      if (!flatten_leaves(module, pointee, "", &location, component, interp, centroid, &var.leaves, &why))
        return fail(why);
      if (stage == spv::ExecutionModel::Fragment && !var.is_input &&
          module.has_decoration(id, spv::Decoration::Index, &value) && value != 0) {
        // Dual-source blending: the second source, Location 0 Index 1 (lavapipe's
        // maxFragmentDualSrcAttachments is 1).
        for (InterfaceLeaf& leaf : var.leaves) {
          if (value != 1 || leaf.location != 0 || leaf.kind != ScalarKind::f32)
            return fail("unsupported: an Index 1 output other than a float colour at location 0");
          leaf.index = 1;
        }
      }
    }
    for (const InterfaceBuiltin& b : var.builtins)
      if (b.used && !builtin_supported(stage, var.is_input, b.builtin))
        return fail("unsupported: builtin " + builtin_label(b.builtin) + (var.is_input ? " input" : " output") +
                    " in the " + (stage == spv::ExecutionModel::Vertex ? "vertex" : "fragment") + " stage");
    iface.variables.push_back(std::move(var));
  }

  // Now edit. Every Input/Output variable of the module (other entry points' too) becomes
  // Private, so the module stays valid without entry points.
  std::set<uint32_t> io_variables;
  for (Instruction& inst : module.instructions()) {
    if (inst.opcode == Op::OpFunction) break;
    if (inst.opcode == Op::OpTypePointer) {
      spv::StorageClass storage = spv::StorageClass(inst.operands[1]);
      if (storage == spv::StorageClass::Input || storage == spv::StorageClass::Output)
        inst.operands[1] = uint32_t(spv::StorageClass::Private);
    } else if (inst.opcode == Op::OpVariable) {
      spv::StorageClass storage = spv::StorageClass(inst.operands[2]);
      if (storage == spv::StorageClass::Input || storage == spv::StorageClass::Output) {
        inst.operands[2] = uint32_t(spv::StorageClass::Private);
        io_variables.insert(inst.operands[1]);
      }
    }
  }
  // Layout decorations (ArrayStride, MatrixStride, Offset) on the types of interface
  // variables: the wrapper's GLSL declares the same types without them, and the linker
  // takes a decorated and an undecorated type for different ones (zink decorates its
  // ClipDistance array with ArrayStride 4). They mean nothing for Private variables; a type
  // a laid-out buffer shares keeps them, and its interface variable is refused.
  std::set<uint32_t> laid_out = layout_types(module);
  std::set<uint32_t> interface_types;
  for (const InterfaceVariable& var : iface.variables) {
    const Instruction* pointer = module.definition(module.definition(var.id)->operands[0]);
    collect_nested_types(module, pointer->operands[2], &interface_types);
  }
  for (uint32_t t : interface_types)
    if (laid_out.count(t) && has_layout_decoration(module, t))
      return fail("unsupported: an interface variable whose type a buffer's layout also decorates");

  std::vector<Instruction> kept;
  kept.reserve(module.instructions().size());
  for (Instruction& inst : module.instructions()) {
    bool drop = false;
    switch (inst.opcode) {
      case Op::OpEntryPoint:
      case Op::OpExecutionMode:
      case Op::OpExecutionModeId: drop = true; break;
      case Op::OpDecorate:
        drop = io_variables.count(inst.operands[0]) && is_interface_decoration(spv::Decoration(inst.operands[1]));
        drop = drop || (interface_structs.count(inst.operands[0]) &&
                        spv::Decoration(inst.operands[1]) == spv::Decoration::Block);
        drop = drop || (interface_types.count(inst.operands[0]) && is_layout_decoration(spv::Decoration(inst.operands[1])));
        break;
      case Op::OpMemberDecorate:
        drop = interface_structs.count(inst.operands[0]) && is_interface_decoration(spv::Decoration(inst.operands[2]));
        drop = drop || (interface_types.count(inst.operands[0]) && is_layout_decoration(spv::Decoration(inst.operands[2])));
        break;
      default: break;
    }
    if (!drop) kept.push_back(std::move(inst));
  }
  module.instructions() = std::move(kept);
  module.invalidate();

  auto linkage = [&](uint32_t id, const std::string& name) {
    std::vector<uint32_t> literals = encode_string(name);
    literals.push_back(uint32_t(spv::LinkageType::Export));
    module.add_decoration(id, spv::Decoration::LinkageAttributes, literals);
  };
  module.add_capability(spv::Capability::Linkage);
  linkage(entry_function, kEntryLinkName);
  for (const InterfaceVariable& var : iface.variables) linkage(var.id, var.link_name);
  outcome.ok = true;
  return outcome;
}

}  // namespace pom::shader
