// A small, typed model of one SPIR-V module: the header and the instruction stream, with
// the few queries and edits the shader translator needs (definitions by id, decorations,
// names, type lookup/creation, section-aware insertion). Instructions are kept verbatim:
// anything the translator does not touch is written back exactly as it was read.
// Opcodes and enums come from spirv-headers (spirv.hpp11).
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#define SPV_ENABLE_UTILITY_CODE
#include <spirv/unified1/spirv.hpp11>

namespace pom::shader {

struct Instruction {
  spv::Op opcode = spv::Op::OpNop;
  std::vector<uint32_t> operands;  // every word after the opcode/word-count word

  Instruction() = default;
  Instruction(spv::Op op, std::vector<uint32_t> words) : opcode(op), operands(std::move(words)) {}

  bool has_result_type() const;
  bool has_result_id() const;
  uint32_t result_type() const { return has_result_type() ? operands[0] : 0; }
  uint32_t result_id() const;
  // Index of the first operand after the result type / result id.
  size_t first_argument() const { return size_t(has_result_type()) + size_t(has_result_id()); }
  uint32_t argument(size_t i) const { return operands[first_argument() + i]; }
  size_t argument_count() const { return operands.size() - first_argument(); }
};

// Literal string operands (nul-terminated, padded to whole words).
std::vector<uint32_t> encode_string(const std::string& text);
// Decodes the string that starts at operand `first`; `words_used` receives its length.
std::string decode_string(const std::vector<uint32_t>& operands, size_t first, size_t* words_used = nullptr);

// Logical layout sections (SPIR-V spec 2.4), used to insert new instructions in order.
enum class Section {
  capability,
  extension,
  ext_inst_import,
  memory_model,
  entry_point,
  execution_mode,
  debug,
  annotation,
  global,  // types, constants, module-scope variables, OpUndef, OpLine
  function,
};
Section section_of(spv::Op op);

class SpirvModule {
 public:
  // Parses a binary; returns false with `error` set if it is not a well-formed stream.
  bool parse(const uint32_t* words, size_t word_count, std::string* error);
  std::vector<uint32_t> serialize() const;

  uint32_t version() const { return version_; }
  uint32_t allocate_id() { return bound_++; }
  uint32_t bound() const { return bound_; }

  std::vector<Instruction>& instructions() { return instructions_; }
  const std::vector<Instruction>& instructions() const { return instructions_; }

  // The instruction defining `id`, or nullptr. Rebuilt lazily after edits.
  const Instruction* definition(uint32_t id) const;
  // OpName of `id` ("" when none).
  std::string name_of(uint32_t id) const;
  // True when `id` carries decoration `decoration`; `value` receives its first literal.
  bool has_decoration(uint32_t id, spv::Decoration decoration, uint32_t* value = nullptr) const;
  bool has_member_decoration(uint32_t struct_id, uint32_t member, spv::Decoration decoration,
                             uint32_t* value = nullptr) const;
  bool has_capability(spv::Capability capability) const;

  // Inserts at the end of a section (before the first instruction of a later section).
  void insert_in_section(Section section, Instruction instruction);
  void add_capability(spv::Capability capability);
  void add_extension(const std::string& name);
  void add_decoration(uint32_t id, spv::Decoration decoration, std::vector<uint32_t> literals = {});
  void add_name(uint32_t id, const std::string& name);

  // Type and constant helpers: return an existing matching declaration or append one.
  uint32_t type_void();
  uint32_t type_bool();
  uint32_t type_int(uint32_t width, bool is_signed);
  uint32_t type_float(uint32_t width);
  uint32_t type_vector(uint32_t component, uint32_t count);
  uint32_t type_pointer(spv::StorageClass storage, uint32_t pointee);
  uint32_t type_function(uint32_t return_type, const std::vector<uint32_t>& parameters);
  uint32_t constant_u32(uint32_t value);
  uint32_t constant_bool(bool value);
  uint32_t constant_null(uint32_t type);

  // Called after direct edits of instructions() so that lookups are rebuilt.
  void invalidate() { index_valid_ = false; }

 private:
  void rebuild_index() const;
  uint32_t find_or_add_global(spv::Op op, std::vector<uint32_t> operands_without_result);

  uint32_t magic_ = 0x07230203;
  uint32_t version_ = 0x00010000;
  uint32_t generator_ = 0;
  uint32_t bound_ = 1;
  uint32_t schema_ = 0;
  std::vector<Instruction> instructions_;

  mutable bool index_valid_ = false;
  mutable std::unordered_map<uint32_t, size_t> definitions_;
};

}  // namespace pom::shader
