// Fragment operation rewrites (see fragment_rewriter.h).
#include "shader/fragment_rewriter.h"

#include <algorithm>
#include <map>

#include "shader/fragment_control_flow.h"
#include "shader/fragment_input_attachments.h"
#include "shader/texel_requests.h"

namespace pom::shader {
namespace {

using spv::Op;

// Operand words following each image-operand bit, in bit order (SPIR-V 3.14).
uint32_t image_operand_words(uint32_t bit) {
  switch (spv::ImageOperandsMask(bit)) {
    case spv::ImageOperandsMask::Grad: return 2;
    case spv::ImageOperandsMask::NonPrivateTexel:
    case spv::ImageOperandsMask::VolatileTexel:
    case spv::ImageOperandsMask::SignExtend:
    case spv::ImageOperandsMask::ZeroExtend:
    case spv::ImageOperandsMask::Nontemporal: return 0;
    default: return 1;
  }
}

class FragmentRewriter {
 public:
  FragmentRewriter(SpirvModule& module, const FragmentWrapperOptions& options, FragmentHelperUse* helpers)
      : m_(module), options_(options), helpers_(helpers) {}

  bool run(std::string* message);

 private:
  // Declares (once) an imported helper "name" of type ret(ptr-to-Function arg...).
  uint32_t helper(const std::string& name, uint32_t return_type, const std::vector<uint32_t>& value_types);
  // A Function-storage temporary in the current function, for a by-pointer argument.
  uint32_t temporary(uint32_t value_type);
  // Emits a call of helper `name` with value arguments, returning the result id.
  uint32_t call(std::vector<Instruction>& out, const std::string& name, uint32_t return_type,
                const std::vector<std::pair<uint32_t, uint32_t>>& typed_args);
  // The helpers' suffix of a 32-bit scalar or vector type: "f1", "v2".."v4" for floats,
  // "i1"/"iv2".. and "u1"/"uv2".. for ints and uints (not with `float_only`); `count`:
  // its components.
  bool type_suffix(uint32_t type, bool float_only, std::string* suffix, uint32_t* count = nullptr);
  bool float_type_suffix(uint32_t type, std::string* suffix, uint32_t* count) {
    return type_suffix(type, true, suffix, count);
  }
  // The pom_half_* helper suffix (any 32-bit scalar or vector kind).
  bool half_helper_suffix(uint32_t type, std::string* suffix) { return type_suffix(type, false, suffix); }
  bool rewrite_sample(const Instruction& inst, std::vector<Instruction>& out, std::string* message);
  // The application's own explicit-LOD 2D samples through a possibly anisotropic sampler
  // (options_.anisotropic_samplers): gradients as rewrite_sample's, a LOD by quad pairs.
  bool rewrite_explicit_sample(const Instruction& inst, std::vector<Instruction>& out, std::string* message);
  // Emits the sample `op` (`operands` as the instruction's: result type, result, sampled
  // image, coordinate, [reference,] image-operand mask and words) twice, the second time
  // with the 8-lane vector's quads exchanged, each quad keeping its lanes-0-3 result
  // (rewrite_sample says why). `grad_type`: the Grad words' type (0: their definitions').
  bool emit_sample_per_vector_half(std::vector<Instruction>& out, Op op, std::vector<uint32_t> operands, bool dref,
                                   const std::map<uint32_t, std::vector<uint32_t>>& operand_by_bit, uint32_t grad_type,
                                   std::string* message);
  bool rewrite_query_lod(const Instruction& inst, std::vector<Instruction>& out, std::string* message);
  // OpImageRead of a former input attachment -> OpImageFetch at the pixel plus the offset.
  bool rewrite_subpass_read(const Instruction& inst, std::vector<Instruction>& out, std::string* message);
  // The OpTypeImage of a sampled-image value, or nullptr.
  const Instruction* image_type_of(uint32_t sampled_image) const;
  // textureSize(s, 0) of the sampled image's view, as int / ivec<dims> (array layers
  // dropped): the size llvmpipe scales the gradients with.
  uint32_t view_size(std::vector<Instruction>& out, uint32_t sampled_image, uint32_t image_type_id, uint32_t dims);
  // The (set, binding) of the sampler a sampled-image value was made from: an OpLoad of
  // a combined image sampler variable, or OpSampledImage of an OpLoad of a sampler one.
  bool sampler_binding(uint32_t sampled_image, uint32_t* set, uint32_t* binding) const;
  // The index in options_.samplers of the state of the sampler a sampled-image value goes
  // through; false with `message` set (unsupported) when it is unknown. `what` names the
  // operation in the message.
  bool sampler_state_index(uint32_t sampled_image, const std::string& what, uint32_t* index,
                           std::string* message) const;
  // The coordinates the LOD is computed from (P, or P.xy / q for Proj), `dims` of them.
  uint32_t lod_coordinates(std::vector<Instruction>& out, uint32_t coord, uint32_t coord_count, uint32_t dims,
                           bool proj);
  // After a rewritten sample: the call that counts its texel-block request for the
  // statistics (texel_requests.h), from the LOD coordinates `coord` and the shader's bias
  // (0: none).
  void count_texel_request(std::vector<Instruction>& out, uint32_t sampled_image, uint32_t image_type_id,
                           uint32_t dims, uint32_t coord, uint32_t bias);

  SpirvModule& m_;
  const FragmentWrapperOptions& options_;
  FragmentHelperUse* helpers_;
  std::map<std::string, uint32_t> declared_;  // helper name -> function id
  std::vector<Instruction> declarations_;     // helper OpFunction ... OpFunctionEnd
  std::vector<Instruction> pending_variables_;  // temporaries of the current function
  InputAttachmentRewrite input_attachments_;
};

bool FragmentRewriter::type_suffix(uint32_t type, bool float_only, std::string* suffix, uint32_t* count) {
  const Instruction* t = m_.definition(type);
  if (!t) return false;
  uint32_t n = 1;
  if (t->opcode == Op::OpTypeVector) {
    n = t->operands[2];
    t = m_.definition(t->operands[1]);
  }
  if (!t || n > 4) return false;
  std::string prefix;
  if (t->opcode == Op::OpTypeFloat && t->operands[1] == 32) {
    prefix = "";
  } else if (!float_only && t->opcode == Op::OpTypeInt && t->operands[1] == 32) {
    prefix = t->operands[2] ? "i" : "u";
  } else {
    return false;
  }
  *suffix = n == 1 ? (prefix.empty() ? "f" : prefix) + "1" : prefix + "v" + std::to_string(n);
  if (count) *count = n;
  return true;
}

uint32_t FragmentRewriter::helper(const std::string& name, uint32_t return_type,
                                  const std::vector<uint32_t>& value_types) {
  auto it = declared_.find(name);
  if (it != declared_.end()) return it->second;
  std::vector<uint32_t> pointer_types;
  for (uint32_t t : value_types) pointer_types.push_back(m_.type_pointer(spv::StorageClass::Function, t));
  uint32_t function_type = m_.type_function(return_type, pointer_types);
  uint32_t id = m_.allocate_id();
  declarations_.push_back(Instruction(Op::OpFunction, {return_type, id, 0u, function_type}));
  for (uint32_t p : pointer_types) declarations_.push_back(Instruction(Op::OpFunctionParameter, {p, m_.allocate_id()}));
  declarations_.push_back(Instruction(Op::OpFunctionEnd, {}));
  std::vector<uint32_t> literals = encode_string(name);
  literals.push_back(uint32_t(spv::LinkageType::Import));
  m_.add_decoration(id, spv::Decoration::LinkageAttributes, literals);
  declared_[name] = id;
  helpers_->functions.push_back(name);
  return id;
}

uint32_t FragmentRewriter::temporary(uint32_t value_type) {
  uint32_t pointer = m_.type_pointer(spv::StorageClass::Function, value_type);
  uint32_t id = m_.allocate_id();
  pending_variables_.push_back(Instruction(Op::OpVariable, {pointer, id, uint32_t(spv::StorageClass::Function)}));
  return id;
}

uint32_t FragmentRewriter::call(std::vector<Instruction>& out, const std::string& name, uint32_t return_type,
                                const std::vector<std::pair<uint32_t, uint32_t>>& typed_args) {
  std::vector<uint32_t> types;
  for (const auto& [type, value] : typed_args) types.push_back(type);
  uint32_t function = helper(name, return_type, types);
  std::vector<uint32_t> operands = {return_type, m_.allocate_id(), function};
  for (const auto& [type, value] : typed_args) {
    uint32_t tmp = temporary(type);
    out.push_back(Instruction(Op::OpStore, {tmp, value}));
    operands.push_back(tmp);
  }
  uint32_t result = operands[1];
  out.push_back(Instruction(Op::OpFunctionCall, std::move(operands)));
  return result;
}

const Instruction* FragmentRewriter::image_type_of(uint32_t sampled_image) const {
  const Instruction* value = m_.definition(sampled_image);
  const Instruction* type = value ? m_.definition(value->operands[0]) : nullptr;
  return type && type->opcode == Op::OpTypeSampledImage ? m_.definition(type->operands[1]) : nullptr;
}

uint32_t FragmentRewriter::view_size(std::vector<Instruction>& out, uint32_t sampled_image,
                                     uint32_t image_type_id, uint32_t dims) {
  // OpTypeImage: result, sampled type, Dim, Depth, Arrayed, MS, Sampled, Format. Read
  // first: the type and constant helpers below may reallocate the instruction list (so
  // callers pass the id, not a pointer into it).
  const Instruction* image_type = m_.definition(image_type_id);
  const spv::Dim dim = spv::Dim(image_type->operands[2]);
  const bool arrayed = image_type->operands[4] != 0;
  if (dim == spv::Dim::Rect || image_type->operands[5] != 0) return 0;
  m_.add_capability(spv::Capability::ImageQuery);
  const uint32_t i32 = m_.type_int(32, true);
  const uint32_t components = dims + (arrayed ? 1u : 0u);
  const uint32_t query_type = components == 1 ? i32 : m_.type_vector(i32, components);
  uint32_t image = m_.allocate_id();
  out.push_back(Instruction(Op::OpImage, {image_type_id, image, sampled_image}));
  uint32_t size = m_.allocate_id();
  out.push_back(Instruction(Op::OpImageQuerySizeLod, {query_type, size, image, m_.constant_u32(0)}));
  if (!arrayed) return size;
  uint32_t trimmed = m_.allocate_id();
  if (dims == 1) {
    out.push_back(Instruction(Op::OpCompositeExtract, {i32, trimmed, size, 0u}));
  } else {
    std::vector<uint32_t> shuffle = {m_.type_vector(i32, dims), trimmed, size, size};
    for (uint32_t i = 0; i < dims; ++i) shuffle.push_back(i);
    out.push_back(Instruction(Op::OpVectorShuffle, shuffle));
  }
  return trimmed;
}

bool FragmentRewriter::sampler_binding(uint32_t sampled_image, uint32_t* set, uint32_t* binding) const {
  const Instruction* value = m_.definition(sampled_image);
  if (value && value->opcode == Op::OpSampledImage) value = m_.definition(value->operands[3]);
  while (value && value->opcode == Op::OpCopyObject) value = m_.definition(value->operands[2]);
  if (!value || value->opcode != Op::OpLoad) return false;
  const Instruction* variable = m_.definition(value->operands[2]);
  if (!variable || variable->opcode != Op::OpVariable) return false;  // arrays: element unknown
  return m_.has_decoration(variable->operands[1], spv::Decoration::DescriptorSet, set) &&
         m_.has_decoration(variable->operands[1], spv::Decoration::Binding, binding);
}

bool FragmentRewriter::sampler_state_index(uint32_t sampled_image, const std::string& what, uint32_t* index,
                                           std::string* message) const {
  uint32_t set = 0, binding = 0;
  if (!sampler_binding(sampled_image, &set, &binding)) {
    *message = "unsupported: " + what + " through a sampler that is not a plain descriptor variable";
    return false;
  }
  for (uint32_t i = 0; i < options_.samplers.size(); ++i)
    if (options_.samplers[i].set == set && options_.samplers[i].binding == binding) {
      *index = i;
      return true;
    }
  *message = "unsupported: " + what + " needs the sampler's state (set " + std::to_string(set) + ", binding " +
             std::to_string(binding) + ") in FragmentWrapperOptions::samplers";
  return false;
}

uint32_t FragmentRewriter::lod_coordinates(std::vector<Instruction>& out, uint32_t coord, uint32_t coord_count,
                                           uint32_t dims, bool proj) {
  const uint32_t f32 = m_.type_float(32);
  const uint32_t grad_type = dims == 1 ? f32 : m_.type_vector(f32, dims);
  if (proj) {
    uint32_t q = m_.allocate_id();
    out.push_back(Instruction(Op::OpCompositeExtract, {f32, q, coord, coord_count - 1}));
    uint32_t one_over_q = m_.allocate_id();
    uint32_t one = 0;
    for (const Instruction& c : m_.instructions()) {
      if (c.opcode == Op::OpFunction) break;
      if (c.opcode == Op::OpConstant && c.operands[0] == f32 && c.operands[2] == 0x3f800000u) one = c.operands[1];
    }
    if (!one) {
      one = m_.allocate_id();
      m_.insert_in_section(Section::global, Instruction(Op::OpConstant, {f32, one, 0x3f800000u}));
    }
    out.push_back(Instruction(Op::OpFDiv, {f32, one_over_q, one, q}));
    uint32_t xy = m_.allocate_id();
    if (dims == 1)
      out.push_back(Instruction(Op::OpCompositeExtract, {f32, xy, coord, 0u}));
    else {
      std::vector<uint32_t> shuffle = {grad_type, xy, coord, coord};
      for (uint32_t i = 0; i < dims; ++i) shuffle.push_back(i);
      out.push_back(Instruction(Op::OpVectorShuffle, shuffle));
    }
    uint32_t projected = m_.allocate_id();
    out.push_back(Instruction(dims == 1 ? Op::OpFMul : Op::OpVectorTimesScalar, {grad_type, projected, xy, one_over_q}));
    return projected;
  }
  if (coord_count == dims) return coord;
  uint32_t trimmed = m_.allocate_id();
  if (dims == 1)
    out.push_back(Instruction(Op::OpCompositeExtract, {f32, trimmed, coord, 0u}));
  else {
    std::vector<uint32_t> shuffle = {grad_type, trimmed, coord, coord};
    for (uint32_t i = 0; i < dims; ++i) shuffle.push_back(i);
    out.push_back(Instruction(Op::OpVectorShuffle, shuffle));
  }
  return trimmed;
}

bool FragmentRewriter::rewrite_query_lod(const Instruction& inst, std::vector<Instruction>& out, std::string* message) {
  const uint32_t result_type = inst.operands[0], result = inst.operands[1], sampled_image = inst.operands[2];
  const uint32_t coord = inst.operands[3];
  const Instruction* image_type = image_type_of(sampled_image);
  if (!image_type) {
    *message = "error: OpImageQueryLod of an unknown image type";
    return false;
  }
  const uint32_t image_type_id = image_type->operands[0];  // `image_type` dies with new types
  uint32_t dims = 0;
  const bool cube = spv::Dim(image_type->operands[2]) == spv::Dim::Cube;
  switch (spv::Dim(image_type->operands[2])) {
    case spv::Dim::Dim1D: dims = 1; break;
    case spv::Dim::Dim2D: dims = 2; break;
    case spv::Dim::Dim3D:
    case spv::Dim::Cube: dims = 3; break;  // a cube's LOD comes from the 3D direction
    default: *message = "unsupported: OpImageQueryLod of this image dimension"; return false;
  }
  uint32_t index = 0;
  if (!sampler_state_index(sampled_image, "OpImageQueryLod", &index, message)) return false;
  std::string suffix;
  uint32_t coord_count = 0;
  const Instruction* coord_def = m_.definition(coord);
  if (!coord_def || !float_type_suffix(coord_def->result_type(), &suffix, &coord_count) || coord_count < dims) {
    *message = "unsupported: OpImageQueryLod with non-float coordinates";
    return false;
  }
  const uint32_t f32 = m_.type_float(32), i32 = m_.type_int(32, true);
  const uint32_t coord_type = dims == 1 ? f32 : m_.type_vector(f32, dims);
  const uint32_t size_dims = cube ? 2 : dims;  // a cube face's size
  const uint32_t size_type = size_dims == 1 ? i32 : m_.type_vector(i32, size_dims);
  uint32_t p = lod_coordinates(out, coord, coord_count, dims, false);
  uint32_t size = view_size(out, sampled_image, image_type_id, size_dims);
  if (!size) {
    *message = "unsupported: OpImageQueryLod of a multisampled image";
    return false;
  }
  uint32_t image = m_.allocate_id();
  out.push_back(Instruction(Op::OpImage, {image_type_id, image, sampled_image}));
  uint32_t levels = m_.allocate_id();
  out.push_back(Instruction(Op::OpImageQueryLevels, {i32, levels, image}));
  const std::string helper = cube ? "pom_query_lod_cube_s" : "pom_query_lod_d" + std::to_string(dims) + "_s";
  uint32_t value = call(out, helper + std::to_string(index), result_type,
                        {{coord_type, p}, {size_type, size}, {i32, levels}});
  out.push_back(Instruction(Op::OpCopyObject, {result_type, result, value}));
  return true;
}

bool FragmentRewriter::rewrite_subpass_read(const Instruction& inst, std::vector<Instruction>& out,
                                            std::string* message) {
  // OpImageRead: result type, result, image, coordinate [, image operands].
  if (inst.operands.size() > 4) {
    *message = "unsupported: image operands on subpassLoad";
    return false;
  }
  const uint32_t i32 = m_.type_int(32, true), ivec2 = m_.type_vector(i32, 2);
  const Instruction* coord = m_.definition(inst.operands[3]);
  if (!coord || coord->result_type() != ivec2) {
    *message = "unsupported: subpassLoad with a coordinate that is not an ivec2";
    return false;
  }
  uint32_t pixel = call(out, "pom_pixel_coord", ivec2, {});
  uint32_t at = m_.allocate_id();
  out.push_back(Instruction(Op::OpIAdd, {ivec2, at, pixel, inst.operands[3]}));
  out.push_back(Instruction(Op::OpImageFetch, {inst.operands[0], inst.operands[1], inst.operands[2], at,
                                               uint32_t(spv::ImageOperandsMask::Lod), m_.constant_u32(0)}));
  return true;
}

namespace {

// The image operands of a sample instruction by mask bit, after the reference if `dref`.
std::map<uint32_t, std::vector<uint32_t>> image_operands_by_bit(const Instruction& inst, bool dref) {
  size_t at = dref ? 5 : 4;
  const uint32_t mask = at < inst.operands.size() ? inst.operands[at++] : 0u;
  std::map<uint32_t, std::vector<uint32_t>> operand_by_bit;
  for (uint32_t bit = 1; bit != 0 && bit <= mask; bit <<= 1) {
    if (!(mask & bit)) continue;
    std::vector<uint32_t> words(inst.operands.begin() + long(at), inst.operands.begin() + long(at + image_operand_words(bit)));
    at += image_operand_words(bit);
    operand_by_bit[bit] = words;
  }
  return operand_by_bit;
}

}  // namespace

bool FragmentRewriter::rewrite_sample(const Instruction& inst, std::vector<Instruction>& out, std::string* message) {
  const bool dref = inst.opcode == Op::OpImageSampleDrefImplicitLod || inst.opcode == Op::OpImageSampleProjDrefImplicitLod;
  const bool proj = inst.opcode == Op::OpImageSampleProjImplicitLod || inst.opcode == Op::OpImageSampleProjDrefImplicitLod;
  uint32_t result_type = inst.operands[0], result = inst.operands[1], sampled_image = inst.operands[2];
  uint32_t coord = inst.operands[3];
  const uint32_t dref_value = dref ? inst.operands[4] : 0u;
  std::map<uint32_t, std::vector<uint32_t>> operand_by_bit = image_operands_by_bit(inst, dref);

  // The image's dimensionality decides how many coordinates take gradients.
  const Instruction* image_type = image_type_of(sampled_image);
  if (!image_type) {
    *message = "error: implicit-LOD sample of an unknown image type";
    return false;
  }
  const uint32_t image_type_id = image_type->operands[0];  // `image_type` dies with new types
  uint32_t dims = 0;
  const bool cube = spv::Dim(image_type->operands[2]) == spv::Dim::Cube;
  switch (spv::Dim(image_type->operands[2])) {
    case spv::Dim::Dim1D: dims = 1; break;
    case spv::Dim::Dim2D:
    case spv::Dim::Rect: dims = 2; break;
    case spv::Dim::Dim3D:
    case spv::Dim::Cube: dims = 3; break;  // a cube's LOD comes from the 3D direction
    default: *message = "unsupported: implicit-LOD sampling of this image dimension"; return false;
  }
  // A 2D sample through a sampler that may filter anisotropically: llvmpipe's EWA path
  // (below, where each kind of sample says what it needs).
  const bool anisotropic_2d = options_.anisotropic_samplers != AnisotropicSamplers::none && dims == 2 &&
                              spv::Dim(image_type->operands[2]) == spv::Dim::Dim2D;
  auto bias = operand_by_bit.find(uint32_t(spv::ImageOperandsMask::Bias));
  const uint32_t bias_value = bias != operand_by_bit.end() ? bias->second[0] : 0u;
  if (bias != operand_by_bit.end() && operand_by_bit.count(uint32_t(spv::ImageOperandsMask::MinLod))) {
    *message = "unsupported: MinLod with a bias (the sample becomes an explicit-Lod one)";
    return false;
  }
  bool two_halves = false;
  std::string coord_suffix;
  uint32_t coord_count = 0;
  uint32_t coord_type = m_.definition(coord) ? m_.definition(coord)->result_type() : 0;
  if (!float_type_suffix(coord_type, &coord_suffix, &coord_count)) {
    *message = "unsupported: implicit-LOD sampling with non-float coordinates";
    return false;
  }
  const uint32_t f32 = m_.type_float(32);
  const uint32_t grad_type = dims == 1 ? f32 : m_.type_vector(f32, dims);
  uint32_t grad_coord = lod_coordinates(out, coord, coord_count, dims, proj);
  if (cube) {
    // llvmpipe selects the face, transforms the fine derivatives and takes the LOD per
    // pixel, for implicit LOD as for explicit gradients (fragment_lod.h): without a bias
    // the sample becomes an explicit-gradient one with the fine derivatives of the
    // direction; with one, llvmpipe's LOD plus bias is computed and sampled with.
    if (bias != operand_by_bit.end()) {
      const uint32_t i32 = m_.type_int(32, true);
      uint32_t size = view_size(out, sampled_image, image_type_id, 2);
      if (!size) {
        *message = "error: implicit-LOD sampling of a multisampled cube map";
        return false;
      }
      uint32_t lod = call(out, "pom_lod_cube_bias", f32,
                          {{grad_type, grad_coord}, {m_.type_vector(i32, 2), size}, {f32, bias->second[0]}});
      operand_by_bit.erase(bias);
      operand_by_bit[uint32_t(spv::ImageOperandsMask::Lod)] = {lod};
    } else {
      uint32_t dx = call(out, "pom_dpdx_v3", grad_type, {{grad_type, grad_coord}});
      uint32_t dy = call(out, "pom_dpdy_v3", grad_type, {{grad_type, grad_coord}});
      operand_by_bit[uint32_t(spv::ImageOperandsMask::Grad)] = {dx, dy};
    }
  } else if (bias != operand_by_bit.end()) {
    // llvmpipe adds the bias to log2 of the gradients' rho, and rounds it per its own
    // rules: compute that LOD as it does and sample with it (fragment_lod.h).
    uint32_t size = view_size(out, sampled_image, image_type_id, dims);
    if (!size) {
      *message = "unsupported: implicit-LOD sampling with bias of a rectangle or multisampled image";
      return false;
    }
    const uint32_t size_type = dims == 1 ? m_.type_int(32, true) : m_.type_vector(m_.type_int(32, true), dims);
    // Through an anisotropic sampler llvmpipe takes the LOD from lp_build_pmin and
    // filters with its EWA path, whose level sizes need the vector halves (below).
    if (anisotropic_2d && options_.anisotropic_samplers == AnisotropicSamplers::some) {
      *message = "unsupported: a biased 2D sample while the device has samplers with and without anisotropy "
                 "(the LOD differs, and which one the draw binds is not known)";
      return false;
    }
    uint32_t lod = call(out, anisotropic_2d ? std::string("pom_lod_aniso_bias_d2") : "pom_lod_bias_d" + std::to_string(dims),
                        f32, {{grad_type, grad_coord}, {size_type, size}, {f32, bias->second[0]}});
    operand_by_bit.erase(bias);
    operand_by_bit[uint32_t(spv::ImageOperandsMask::Lod)] = {lod};
    two_halves = anisotropic_2d;
  } else {
    std::string suffix = dims == 1 ? "f1" : "v" + std::to_string(dims);
    uint32_t dx = call(out, "pom_gradx_" + suffix, grad_type, {{grad_type, grad_coord}});
    uint32_t dy = call(out, "pom_grady_" + suffix, grad_type, {{grad_type, grad_coord}});
    operand_by_bit[uint32_t(spv::ImageOperandsMask::Grad)] = {dx, dy};
    // An anisotropic sampler (which the shader cannot see) makes llvmpipe filter a 2D
    // sample with its EWA path (lp_build_sample_aniso), which takes the footprint from the
    // coordinates' quad differences and divides the texel positions it visits by the
    // level's width and height, taken from the level-size vector at elements 0 and 4 for
    // lanes 0-3 and 4-7. In a fragment shader the LOD is per quad and that vector holds
    // (w, h, d, _) per quad, so each quad gets its own level's size. In a compute shader an
    // explicit-gradient LOD is per lane, the vector holds (w, h, d, _) per lane, and lanes
    // 4-7 get lane 1's level size: the other quad's. Where the two quads' levels differ,
    // the second quad fetches other texels (Sascha Willems' samples ask for anisotropy 8).
    // So the sample runs twice, the second time with the vector's quads exchanged, and each
    // quad takes the result it got in lanes 0-3, as the fragment shader computes it.
    // Without anisotropy the second run gives the same values (the LOD is per lane), so
    // it is left out only where no sampler of the device filters anisotropically.
    two_halves = anisotropic_2d;
  }
  Op explicit_op = inst.opcode == Op::OpImageSampleImplicitLod       ? Op::OpImageSampleExplicitLod
                   : inst.opcode == Op::OpImageSampleDrefImplicitLod ? Op::OpImageSampleDrefExplicitLod
                   : inst.opcode == Op::OpImageSampleProjImplicitLod ? Op::OpImageSampleProjExplicitLod
                                                                     : Op::OpImageSampleProjDrefExplicitLod;
  std::vector<uint32_t> operands = {result_type, result, sampled_image, coord};
  if (dref) operands.push_back(dref_value);
  uint32_t new_mask = 0;
  for (const auto& [bit, words] : operand_by_bit) new_mask |= bit;
  operands.push_back(new_mask);
  for (const auto& [bit, words] : operand_by_bit) operands.insert(operands.end(), words.begin(), words.end());
  if (!two_halves) {
    out.push_back(Instruction(explicit_op, std::move(operands)));
  } else if (!emit_sample_per_vector_half(out, explicit_op, std::move(operands), dref, operand_by_bit, grad_type,
                                          message)) {
    return false;
  }
  if (options_.count_texel_requests && !cube)
    count_texel_request(out, sampled_image, image_type_id, dims, grad_coord, bias_value);
  return true;
}

bool FragmentRewriter::emit_sample_per_vector_half(std::vector<Instruction>& out, Op op, std::vector<uint32_t> operands,
                                                   bool dref,
                                                   const std::map<uint32_t, std::vector<uint32_t>>& operand_by_bit,
                                                   uint32_t grad_type, std::string* message) {
  const uint32_t result_type = operands[0], result = operands[1], sampled_image = operands[2], coord = operands[3];
  const uint32_t coord_type = m_.definition(coord) ? m_.definition(coord)->result_type() : 0;
  auto type_of = [&](uint32_t id) { return m_.definition(id) ? m_.definition(id)->result_type() : 0u; };
  std::string result_suffix, coord_half;
  if (!half_helper_suffix(result_type, &result_suffix) || !half_helper_suffix(coord_type, &coord_half)) {
    *message = "unsupported: 2D sample of a result or coordinate type without half helpers";
    return false;
  }
  bool unexpected_type = false;
  auto swapped = [&](uint32_t type, uint32_t value) {
    std::string half;
    if (!half_helper_suffix(type, &half)) {
      unexpected_type = true;
      return value;
    }
    return call(out, "pom_half_swap_" + half, type, {{type, value}});
  };
  // The swapped run's operands: the other quad's coordinates, reference, gradients, LOD
  // and non-constant image operands (constant offsets stay).
  std::vector<uint32_t> second = {result_type, m_.allocate_id(), sampled_image, swapped(coord_type, coord)};
  size_t at = 4;
  if (dref) {
    second.push_back(swapped(m_.type_float(32), operands[at]));
    ++at;
  }
  second.push_back(operands[at]);  // the mask
  for (const auto& [bit, words] : operand_by_bit) {
    if (bit == uint32_t(spv::ImageOperandsMask::Grad)) {
      second.push_back(swapped(grad_type ? grad_type : type_of(words[0]), words[0]));
      second.push_back(swapped(grad_type ? grad_type : type_of(words[1]), words[1]));
    } else if (bit == uint32_t(spv::ImageOperandsMask::Lod)) {
      second.push_back(swapped(m_.type_float(32), words[0]));  // a float for sampling
    } else if (bit == uint32_t(spv::ImageOperandsMask::MinLod) || bit == uint32_t(spv::ImageOperandsMask::Offset)) {
      second.push_back(swapped(type_of(words[0]), words[0]));
    } else {
      second.insert(second.end(), words.begin(), words.end());
    }
  }
  if (unexpected_type) {
    *message = "unsupported: 2D sample with an image operand of an unexpected type";
    return false;
  }
  const uint32_t first_result = m_.allocate_id();
  operands[1] = first_result;
  out.push_back(Instruction(op, std::move(operands)));
  const uint32_t second_result = second[1];
  out.push_back(Instruction(op, std::move(second)));
  const uint32_t merged = call(out, "pom_half_merge_" + result_suffix, result_type,
                               {{result_type, first_result}, {result_type, second_result}});
  out.push_back(Instruction(Op::OpCopyObject, {result_type, result, merged}));
  return true;
}

bool FragmentRewriter::rewrite_explicit_sample(const Instruction& inst, std::vector<Instruction>& out,
                                               std::string* message) {
  const Instruction* image_type = image_type_of(inst.operands[2]);
  if (options_.anisotropic_samplers == AnisotropicSamplers::none || !image_type || spv::Dim(image_type->operands[2]) != spv::Dim::Dim2D) {
    out.push_back(inst);
    return true;
  }
  const bool dref = inst.opcode == Op::OpImageSampleDrefExplicitLod || inst.opcode == Op::OpImageSampleProjDrefExplicitLod;
  const std::map<uint32_t, std::vector<uint32_t>> operand_by_bit = image_operands_by_bit(inst, dref);
  // An anisotropic sample takes the EWA path whatever the LOD's origin. With gradients it
  // ignores them and takes its LOD from the coordinates' quad differences, as for an
  // implicit LOD: a fragment shader's is per quad, a compute shader's per lane, hence
  // the vector halves of rewrite_sample.
  if (operand_by_bit.count(uint32_t(spv::ImageOperandsMask::Grad)))
    return emit_sample_per_vector_half(out, inst.opcode, inst.operands, dref, operand_by_bit, 0, message);
  // With a LOD, both stages take it per lane, and lanes 0-3 and 4-7 divide their texel
  // positions by lane 0's and lane 1's level size: the same arithmetic, where the machine
  // shades llvmpipe's 8-lane vectors (FragmentOutputLayout::simd_quad_pairs).
  if (operand_by_bit.count(uint32_t(spv::ImageOperandsMask::Lod))) helpers_->simd_quad_pairs = true;
  out.push_back(inst);
  return true;
}

void FragmentRewriter::count_texel_request(std::vector<Instruction>& out, uint32_t sampled_image,
                                           uint32_t image_type_id, uint32_t dims, uint32_t coord, uint32_t bias) {
  uint32_t size = view_size(out, sampled_image, image_type_id, dims);
  if (!size) return;  // rectangle or multisampled: no mip chain to place the sample in
  const uint32_t i32 = m_.type_int(32, true), f32 = m_.type_float(32);
  uint32_t image = m_.allocate_id();
  out.push_back(Instruction(Op::OpImage, {image_type_id, image, sampled_image}));
  uint32_t levels = m_.allocate_id();
  out.push_back(Instruction(Op::OpImageQueryLevels, {i32, levels, image}));
  const uint32_t coord_type = dims == 1 ? f32 : m_.type_vector(f32, dims);
  const uint32_t size_type = dims == 1 ? i32 : m_.type_vector(i32, dims);
  call(out, texel_request_helper(dims), m_.type_void(),
       {{coord_type, coord}, {size_type, size}, {i32, levels}, {f32, bias ? bias : m_.constant_null(f32)}});
}

bool FragmentRewriter::run(std::string* message) {
  if (!retarget_input_attachments(m_, options_.layer_set, &input_attachments_, message)) return false;
  helpers_->input_attachments = input_attachments_.mask;
  // Any cube image, sampled with implicit or explicit LOD (FragmentOutputLayout::simd_quad_pairs).
  for (const Instruction& i : m_.instructions())
    if (i.opcode == Op::OpTypeImage && spv::Dim(i.operands[2]) == spv::Dim::Cube) helpers_->cube_maps = true;
  std::vector<Instruction> out;
  out.reserve(m_.instructions().size() + 64);
  // Function bodies are rebuilt into `out`; types, constants and decorations the rewrite
  // needs are added to the module itself, whose sections before the functions stay live.
  size_t functions_begin = 0;
  while (functions_begin < m_.instructions().size() && m_.instructions()[functions_begin].opcode != Op::OpFunction)
    ++functions_begin;
  std::vector<Instruction> input(m_.instructions().begin() + long(functions_begin), m_.instructions().end());
  size_t first_block_label = 0;  // position in `out` of the current function's first OpLabel
  bool in_function = false, seen_label = false;
  const uint32_t void_type_in = [&] {
    for (const Instruction& i : m_.instructions())
      if (i.opcode == Op::OpTypeVoid) return i.operands[0];
    return 0u;
  }();
  std::vector<std::pair<size_t, std::vector<Instruction>>> variable_insertions;
  bool discards = false;
  // GLSL.std.450's result ids (its InterpolateAt* instructions read an input by pointer).
  std::vector<uint32_t> glsl_std_450;
  for (const Instruction& i : m_.instructions()) {
    if (i.opcode != Op::OpExtInstImport || i.operands.size() < 2) continue;
    std::string name;
    for (size_t w = 1; w < i.operands.size(); ++w)
      for (int b = 0; b < 4; ++b)
        if (char c = char((i.operands[w] >> (8 * b)) & 0xffu)) name += c;
    if (name == "GLSL.std.450") glsl_std_450.push_back(i.operands[0]);
  }

  for (size_t i = 0; i < input.size(); ++i) {
    const Instruction& inst = input[i];
    switch (inst.opcode) {
      case Op::OpFunction:
        in_function = true;
        seen_label = false;
        out.push_back(inst);
        continue;
      case Op::OpLabel:
        out.push_back(inst);
        if (in_function && !seen_label) {
          seen_label = true;
          first_block_label = out.size() - 1;
        }
        continue;
      case Op::OpFunctionEnd:
        if (!pending_variables_.empty())
          variable_insertions.push_back({first_block_label + 1, std::move(pending_variables_)});
        pending_variables_.clear();
        in_function = false;
        out.push_back(inst);
        continue;
      case Op::OpDPdx:
      case Op::OpDPdy:
      case Op::OpFwidth:
      case Op::OpDPdxFine:
      case Op::OpDPdyFine:
      case Op::OpFwidthFine:
      case Op::OpDPdxCoarse:
      case Op::OpDPdyCoarse:
      case Op::OpFwidthCoarse: {
        std::string suffix;
        if (!float_type_suffix(inst.operands[0], &suffix, nullptr)) {
          *message = "unsupported: derivative of a non-32-bit-float value";
          return false;
        }
        const char* kind = (inst.opcode == Op::OpDPdx || inst.opcode == Op::OpDPdxFine || inst.opcode == Op::OpDPdxCoarse)
                               ? "pom_dpdx_"
                           : (inst.opcode == Op::OpDPdy || inst.opcode == Op::OpDPdyFine || inst.opcode == Op::OpDPdyCoarse)
                               ? "pom_dpdy_"
                               : "pom_fwidth_";
        uint32_t value = call(out, kind + suffix, inst.operands[0], {{inst.operands[0], inst.operands[2]}});
        // Keep the original result id: copy the call's result into it.
        out.push_back(Instruction(Op::OpCopyObject, {inst.operands[0], inst.operands[1], value}));
        continue;
      }
      case Op::OpImageSampleImplicitLod:
      case Op::OpImageSampleDrefImplicitLod:
      case Op::OpImageSampleProjImplicitLod:
      case Op::OpImageSampleProjDrefImplicitLod:
        if (!rewrite_sample(inst, out, message)) return false;
        continue;
      case Op::OpImageSampleExplicitLod:
      case Op::OpImageSampleDrefExplicitLod:
      case Op::OpImageSampleProjExplicitLod:
      case Op::OpImageSampleProjDrefExplicitLod:
        if (!rewrite_explicit_sample(inst, out, message)) return false;
        continue;
      case Op::OpImageSparseSampleImplicitLod:
      case Op::OpImageSparseSampleDrefImplicitLod:
        *message = "unsupported: sparse implicit-LOD sampling";
        return false;
      case Op::OpImageQueryLod:
        if (!rewrite_query_lod(inst, out, message)) return false;
        continue;
      case Op::OpImageRead: {
        const Instruction* image = m_.definition(inst.operands[2]);
        if (image && input_attachments_.image_types.count(image->result_type())) {
          if (!rewrite_subpass_read(inst, out, message)) return false;
          continue;
        }
        out.push_back(inst);
        continue;
      }
      case Op::OpKill:
      case Op::OpTerminateInvocation: {
        uint32_t void_type = void_type_in ? void_type_in : m_.type_void();
        call(out, "pom_demote", void_type, {});
        out.push_back(inst);  // becomes a branch to the enclosing merge (fragment_control_flow.h)
        discards = true;
        continue;
      }
      case Op::OpDemoteToHelperInvocation: {
        uint32_t void_type = void_type_in ? void_type_in : m_.type_void();
        call(out, "pom_demote", void_type, {});
        discards = true;
        continue;
      }
      case Op::OpExtInst: {
        // Inputs are private copies the wrapper interpolated at the pixel centre, which is
        // also the centroid of the machine's single sample; a load then reads the value
        // InterpolateAtCentroid would (lavapipe crashed on it applied to the copy). Other
        // samples and offsets need the input's plane, which the shader no longer has.
        constexpr uint32_t kInterpolateAtCentroid = 76, kInterpolateAtSample = 77, kInterpolateAtOffset = 78;
        const bool glsl = inst.operands.size() >= 5 &&
                          std::find(glsl_std_450.begin(), glsl_std_450.end(), inst.operands[2]) != glsl_std_450.end();
        if (glsl && inst.operands[3] == kInterpolateAtCentroid) {
          out.push_back(Instruction(Op::OpLoad, {inst.operands[0], inst.operands[1], inst.operands[4]}));
          continue;
        }
        if (glsl && (inst.operands[3] == kInterpolateAtSample || inst.operands[3] == kInterpolateAtOffset)) {
          *message = inst.operands[3] == kInterpolateAtSample ? "unsupported: interpolateAtSample"
                                                              : "unsupported: interpolateAtOffset";
          return false;
        }
        out.push_back(inst);
        continue;
      }
      case Op::OpIsHelperInvocationEXT: {
        uint32_t value = call(out, "pom_is_helper", inst.operands[0], {});
        out.push_back(Instruction(Op::OpCopyObject, {inst.operands[0], inst.operands[1], value}));
        continue;
      }
      default: out.push_back(inst); continue;
    }
  }
  for (auto it = variable_insertions.rbegin(); it != variable_insertions.rend(); ++it)
    out.insert(out.begin() + long(it->first), it->second.begin(), it->second.end());

  const HelperDeclarer bool_helper = [this](const std::string& name) { return helper(name, m_.type_bool(), {}); };
  helpers_->discards = discards;
  if (discards && !rewrite_discard_control_flow(m_, out, bool_helper, message)) return false;
  if (!suppress_helper_side_effects(m_, out, bool_helper, message)) return false;

  // Sections before the functions, then the helper declarations (declarations precede
  // definitions), then the rewritten bodies.
  size_t first_function = 0;
  while (first_function < m_.instructions().size() && m_.instructions()[first_function].opcode != Op::OpFunction)
    ++first_function;
  m_.instructions().resize(first_function);
  m_.instructions().insert(m_.instructions().end(), declarations_.begin(), declarations_.end());
  m_.instructions().insert(m_.instructions().end(), out.begin(), out.end());
  m_.invalidate();
  if (!declared_.empty()) m_.add_capability(spv::Capability::Linkage);
  return true;
}

}  // namespace

bool rewrite_fragment_operations(SpirvModule& module, const FragmentWrapperOptions& options, FragmentHelperUse* helpers,
                                 std::string* message) {
  FragmentRewriter rewriter(module, options, helpers);
  return rewriter.run(message);
}

}  // namespace pom::shader
