// Parsing, serialisation and the small edit helpers of SpirvModule (see spirv_module.h).
#include "shader/spirv_module.h"

#include <cstring>

namespace pom::shader {

bool Instruction::has_result_type() const {
  bool result = false, type = false;
  spv::HasResultAndType(opcode, &result, &type);
  return type;
}

bool Instruction::has_result_id() const {
  bool result = false, type = false;
  spv::HasResultAndType(opcode, &result, &type);
  return result;
}

uint32_t Instruction::result_id() const {
  if (!has_result_id()) return 0;
  return operands[has_result_type() ? 1 : 0];
}

std::vector<uint32_t> encode_string(const std::string& text) {
  std::vector<uint32_t> words(text.size() / 4 + 1, 0u);
  std::memcpy(words.data(), text.data(), text.size());
  return words;
}

std::string decode_string(const std::vector<uint32_t>& operands, size_t first, size_t* words_used) {
  std::string text;
  size_t i = first;
  for (; i < operands.size(); ++i) {
    uint32_t word = operands[i];
    bool ended = false;
    for (int b = 0; b < 4; ++b) {
      char c = char((word >> (8 * b)) & 0xffu);
      if (c == 0) {
        ended = true;
        break;
      }
      text.push_back(c);
    }
    if (ended) break;
  }
  if (words_used) *words_used = i - first + 1;
  return text;
}

Section section_of(spv::Op op) {
  using spv::Op;
  switch (op) {
    case Op::OpCapability: return Section::capability;
    case Op::OpExtension: return Section::extension;
    case Op::OpExtInstImport: return Section::ext_inst_import;
    case Op::OpMemoryModel: return Section::memory_model;
    case Op::OpEntryPoint: return Section::entry_point;
    case Op::OpExecutionMode:
    case Op::OpExecutionModeId: return Section::execution_mode;
    case Op::OpString:
    case Op::OpSourceExtension:
    case Op::OpSource:
    case Op::OpSourceContinued:
    case Op::OpName:
    case Op::OpMemberName:
    case Op::OpModuleProcessed: return Section::debug;
    case Op::OpDecorate:
    case Op::OpMemberDecorate:
    case Op::OpDecorationGroup:
    case Op::OpGroupDecorate:
    case Op::OpGroupMemberDecorate:
    case Op::OpDecorateId:
    case Op::OpDecorateString:
    case Op::OpMemberDecorateString: return Section::annotation;
    default: return Section::global;
  }
}

bool SpirvModule::parse(const uint32_t* words, size_t word_count, std::string* error) {
  instructions_.clear();
  invalidate();
  if (word_count < 5 || words[0] != 0x07230203u) {
    *error = "not a SPIR-V binary (bad magic number or too short)";
    return false;
  }
  magic_ = words[0];
  version_ = words[1];
  generator_ = words[2];
  bound_ = words[3];
  schema_ = words[4];
  bool in_functions = false;
  for (size_t at = 5; at < word_count;) {
    uint32_t count = words[at] >> 16;
    if (count == 0 || at + count > word_count) {
      *error = "truncated instruction at word " + std::to_string(at);
      return false;
    }
    Instruction inst(spv::Op(words[at] & 0xffffu),
                     std::vector<uint32_t>(words + at + 1, words + at + count));
    if (size_t(inst.has_result_type()) + size_t(inst.has_result_id()) > inst.operands.size()) {
      *error = "instruction too short at word " + std::to_string(at);
      return false;
    }
    at += count;
    if (inst.opcode == spv::Op::OpFunction) in_functions = true;
    (void)in_functions;
    instructions_.push_back(std::move(inst));
  }
  return true;
}

std::vector<uint32_t> SpirvModule::serialize() const {
  std::vector<uint32_t> out = {magic_, version_, generator_, bound_, schema_};
  for (const Instruction& inst : instructions_) {
    out.push_back(uint32_t(inst.operands.size() + 1) << 16 | uint32_t(inst.opcode));
    out.insert(out.end(), inst.operands.begin(), inst.operands.end());
  }
  return out;
}

void SpirvModule::rebuild_index() const {
  definitions_.clear();
  for (size_t i = 0; i < instructions_.size(); ++i)
    if (uint32_t id = instructions_[i].result_id()) definitions_[id] = i;
  index_valid_ = true;
}

const Instruction* SpirvModule::definition(uint32_t id) const {
  if (!index_valid_) rebuild_index();
  auto it = definitions_.find(id);
  return it == definitions_.end() ? nullptr : &instructions_[it->second];
}

std::string SpirvModule::name_of(uint32_t id) const {
  for (const Instruction& inst : instructions_)
    if (inst.opcode == spv::Op::OpName && inst.operands[0] == id) return decode_string(inst.operands, 1);
  return "";
}

bool SpirvModule::has_decoration(uint32_t id, spv::Decoration decoration, uint32_t* value) const {
  for (const Instruction& inst : instructions_) {
    if (inst.opcode != spv::Op::OpDecorate || inst.operands[0] != id) continue;
    if (spv::Decoration(inst.operands[1]) != decoration) continue;
    if (value) *value = inst.operands.size() > 2 ? inst.operands[2] : 0;
    return true;
  }
  return false;
}

bool SpirvModule::has_member_decoration(uint32_t struct_id, uint32_t member, spv::Decoration decoration,
                                        uint32_t* value) const {
  for (const Instruction& inst : instructions_) {
    if (inst.opcode != spv::Op::OpMemberDecorate || inst.operands[0] != struct_id ||
        inst.operands[1] != member || spv::Decoration(inst.operands[2]) != decoration)
      continue;
    if (value) *value = inst.operands.size() > 3 ? inst.operands[3] : 0;
    return true;
  }
  return false;
}

bool SpirvModule::has_capability(spv::Capability capability) const {
  for (const Instruction& inst : instructions_)
    if (inst.opcode == spv::Op::OpCapability && spv::Capability(inst.operands[0]) == capability) return true;
  return false;
}

void SpirvModule::insert_in_section(Section section, Instruction instruction) {
  size_t at = 0;
  while (at < instructions_.size() && section_of(instructions_[at].opcode) <= section &&
         !(section != Section::function && instructions_[at].opcode == spv::Op::OpFunction))
    ++at;
  if (section == Section::function) at = instructions_.size();
  instructions_.insert(instructions_.begin() + long(at), std::move(instruction));
  invalidate();
}

void SpirvModule::add_capability(spv::Capability capability) {
  if (!has_capability(capability))
    insert_in_section(Section::capability, Instruction(spv::Op::OpCapability, {uint32_t(capability)}));
}

void SpirvModule::add_extension(const std::string& name) {
  for (const Instruction& inst : instructions_)
    if (inst.opcode == spv::Op::OpExtension && decode_string(inst.operands, 0) == name) return;
  insert_in_section(Section::extension, Instruction(spv::Op::OpExtension, encode_string(name)));
}

void SpirvModule::add_decoration(uint32_t id, spv::Decoration decoration, std::vector<uint32_t> literals) {
  std::vector<uint32_t> operands = {id, uint32_t(decoration)};
  operands.insert(operands.end(), literals.begin(), literals.end());
  insert_in_section(Section::annotation, Instruction(spv::Op::OpDecorate, std::move(operands)));
}

void SpirvModule::add_name(uint32_t id, const std::string& name) {
  std::vector<uint32_t> operands = {id};
  std::vector<uint32_t> text = encode_string(name);
  operands.insert(operands.end(), text.begin(), text.end());
  insert_in_section(Section::debug, Instruction(spv::Op::OpName, std::move(operands)));
}

// Types: result id first. Constants: result type first; handled by the callers below.
uint32_t SpirvModule::find_or_add_global(spv::Op op, std::vector<uint32_t> operands_without_result) {
  for (const Instruction& inst : instructions_) {
    if (inst.opcode != op) continue;
    if (inst.operands.size() != operands_without_result.size() + 1) continue;
    if (std::equal(operands_without_result.begin(), operands_without_result.end(), inst.operands.begin() + 1))
      return inst.operands[0];
  }
  uint32_t id = allocate_id();
  operands_without_result.insert(operands_without_result.begin(), id);
  insert_in_section(Section::global, Instruction(op, std::move(operands_without_result)));
  return id;
}

uint32_t SpirvModule::type_void() { return find_or_add_global(spv::Op::OpTypeVoid, {}); }
uint32_t SpirvModule::type_bool() { return find_or_add_global(spv::Op::OpTypeBool, {}); }
uint32_t SpirvModule::type_int(uint32_t width, bool is_signed) {
  return find_or_add_global(spv::Op::OpTypeInt, {width, is_signed ? 1u : 0u});
}
uint32_t SpirvModule::type_float(uint32_t width) { return find_or_add_global(spv::Op::OpTypeFloat, {width}); }
uint32_t SpirvModule::type_vector(uint32_t component, uint32_t count) {
  return find_or_add_global(spv::Op::OpTypeVector, {component, count});
}
uint32_t SpirvModule::type_pointer(spv::StorageClass storage, uint32_t pointee) {
  return find_or_add_global(spv::Op::OpTypePointer, {uint32_t(storage), pointee});
}
uint32_t SpirvModule::type_function(uint32_t return_type, const std::vector<uint32_t>& parameters) {
  std::vector<uint32_t> operands = {return_type};
  operands.insert(operands.end(), parameters.begin(), parameters.end());
  return find_or_add_global(spv::Op::OpTypeFunction, operands);
}

static bool find_constant(const std::vector<Instruction>& instructions, spv::Op op,
                          const std::vector<uint32_t>& operands_after_result, uint32_t type, uint32_t* id) {
  for (const Instruction& inst : instructions) {
    if (inst.opcode != op || inst.operands[0] != type) continue;
    if (inst.operands.size() != operands_after_result.size() + 2) continue;
    if (std::equal(operands_after_result.begin(), operands_after_result.end(), inst.operands.begin() + 2)) {
      *id = inst.operands[1];
      return true;
    }
  }
  return false;
}

uint32_t SpirvModule::constant_u32(uint32_t value) {
  uint32_t type = type_int(32, false), id = 0;
  if (find_constant(instructions_, spv::Op::OpConstant, {value}, type, &id)) return id;
  id = allocate_id();
  insert_in_section(Section::global, Instruction(spv::Op::OpConstant, {type, id, value}));
  return id;
}

uint32_t SpirvModule::constant_bool(bool value) {
  uint32_t type = type_bool(), id = 0;
  spv::Op op = value ? spv::Op::OpConstantTrue : spv::Op::OpConstantFalse;
  if (find_constant(instructions_, op, {}, type, &id)) return id;
  id = allocate_id();
  insert_in_section(Section::global, Instruction(op, {type, id}));
  return id;
}

uint32_t SpirvModule::constant_null(uint32_t type) {
  uint32_t id = 0;
  if (find_constant(instructions_, spv::Op::OpConstantNull, {}, type, &id)) return id;
  id = allocate_id();
  insert_in_section(Section::global, Instruction(spv::Op::OpConstantNull, {type, id}));
  return id;
}

}  // namespace pom::shader
