// Input-attachment retargeting (see fragment_input_attachments.h).
#include "shader/fragment_input_attachments.h"

#include <algorithm>

#include "shader/fragment_wrapper.h"

namespace pom::shader {

using spv::Op;

bool retarget_input_attachments(SpirvModule& m, uint32_t layer_set, InputAttachmentRewrite* out, std::string* message) {
  std::vector<Instruction>& insts = m.instructions();
  for (Instruction& inst : insts) {
    // OpTypeImage: result, sampled type, Dim, Depth, Arrayed, MS, Sampled, Format.
    if (inst.opcode != Op::OpTypeImage || spv::Dim(inst.operands[2]) != spv::Dim::SubpassData) continue;
    if (inst.operands[5] != 0) {
      *message = "unsupported: multisampled input attachments (subpassInputMS)";
      return false;
    }
    inst.operands[2] = uint32_t(spv::Dim::Dim2D);
    inst.operands[6] = 1;  // sampled: read with OpImageFetch
    inst.operands[7] = uint32_t(spv::ImageFormat::Unknown);
    out->image_types.insert(inst.operands[0]);
  }
  if (out->image_types.empty()) return true;
  m.invalidate();

  std::set<uint32_t> pointer_types, arrays;
  for (const Instruction& inst : insts) {
    if (inst.opcode == Op::OpTypePointer && out->image_types.count(inst.operands[2])) pointer_types.insert(inst.operands[0]);
    if ((inst.opcode == Op::OpTypeArray || inst.opcode == Op::OpTypeRuntimeArray) && out->image_types.count(inst.operands[1]))
      arrays.insert(inst.operands[0]);
  }
  for (const Instruction& inst : insts)
    if (inst.opcode == Op::OpTypePointer && arrays.count(inst.operands[2])) {
      *message = "unsupported: arrays of input attachments";
      return false;
    }

  std::set<uint32_t> variables;
  for (const Instruction& inst : insts)
    if (inst.opcode == Op::OpVariable && pointer_types.count(inst.operands[0])) variables.insert(inst.operands[1]);
  for (uint32_t v : variables) {
    uint32_t index = 0;
    if (!m.has_decoration(v, spv::Decoration::InputAttachmentIndex, &index)) {
      *message = "error: input attachment variable without InputAttachmentIndex";
      return false;
    }
    if (index >= 8) {
      *message = "unsupported: input attachment index beyond 7";
      return false;
    }
    out->mask |= 1u << index;
    // The layer's set and binding; InputAttachmentIndex is only valid on subpass data.
    for (Instruction& inst : insts) {
      if (inst.opcode != Op::OpDecorate || inst.operands[0] != v) continue;
      const spv::Decoration d = spv::Decoration(inst.operands[1]);
      if (d == spv::Decoration::DescriptorSet) inst.operands[2] = layer_set;
      if (d == spv::Decoration::Binding) inst.operands[2] = kFragmentInputAttachmentBinding + index;
    }
    insts.erase(std::remove_if(insts.begin(), insts.end(),
                               [v](const Instruction& inst) {
                                 return inst.opcode == Op::OpDecorate && inst.operands[0] == v &&
                                        spv::Decoration(inst.operands[1]) == spv::Decoration::InputAttachmentIndex;
                               }),
                insts.end());
  }
  // Nothing needs subpass data any more (InputAttachment is a fragment-only capability).
  insts.erase(std::remove_if(insts.begin(), insts.end(),
                             [](const Instruction& inst) {
                               return inst.opcode == Op::OpCapability &&
                                      spv::Capability(inst.operands[0]) == spv::Capability::InputAttachment;
                             }),
              insts.end());
  m.invalidate();
  return true;
}

}  // namespace pom::shader
