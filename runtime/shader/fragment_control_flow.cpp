// Discard control flow, loop exits and helper side-effect suppression for translated
// fragment shaders (see fragment_control_flow.h).
#include "shader/fragment_control_flow.h"

#include <algorithm>
#include <map>
#include <unordered_set>

namespace pom::shader {
namespace {

using spv::Op;

struct Block {
  uint32_t label = 0;
  std::vector<Instruction> body;  // after OpLabel, terminator last
  const Instruction& terminator() const { return body.back(); }
  // The OpSelectionMerge / OpLoopMerge before the terminator, or nullptr.
  const Instruction* merge() const {
    if (body.size() < 2) return nullptr;
    const Instruction& m = body[body.size() - 2];
    return m.opcode == Op::OpSelectionMerge || m.opcode == Op::OpLoopMerge ? &m : nullptr;
  }
};

struct Function {
  std::vector<Instruction> head;  // OpFunction, parameters
  std::vector<Block> blocks;
  Instruction end;
};

std::vector<Function> split_functions(const std::vector<Instruction>& functions) {
  std::vector<Function> out;
  for (const Instruction& inst : functions) {
    if (inst.opcode == Op::OpFunction) {
      out.emplace_back();
      out.back().head.push_back(inst);
    } else if (inst.opcode == Op::OpFunctionEnd) {
      out.back().end = inst;
    } else if (inst.opcode == Op::OpLabel) {
      out.back().blocks.push_back({inst.operands[0], {}});
    } else if (out.back().blocks.empty()) {
      out.back().head.push_back(inst);
    } else {
      out.back().blocks.back().body.push_back(inst);
    }
  }
  return out;
}

std::vector<Instruction> join_functions(const std::vector<Function>& functions) {
  std::vector<Instruction> out;
  for (const Function& f : functions) {
    out.insert(out.end(), f.head.begin(), f.head.end());
    for (const Block& b : f.blocks) {
      out.push_back(Instruction(Op::OpLabel, {b.label}));
      out.insert(out.end(), b.body.begin(), b.body.end());
    }
    out.push_back(f.end);
  }
  return out;
}

// Successor labels of a terminator.
std::vector<uint32_t> successors(const SpirvModule& m, const Instruction& t) {
  switch (t.opcode) {
    case Op::OpBranch: return {t.operands[0]};
    case Op::OpBranchConditional: return {t.operands[1], t.operands[2]};
    case Op::OpSwitch: {
      std::vector<uint32_t> out = {t.operands[1]};
      uint32_t literal_words = 1;
      const Instruction* selector = m.definition(t.operands[0]);
      const Instruction* type = selector ? m.definition(selector->result_type()) : nullptr;
      if (type && type->opcode == Op::OpTypeInt && type->operands[1] == 64) literal_words = 2;
      for (size_t i = 2 + literal_words; i < t.operands.size(); i += literal_words + 1) out.push_back(t.operands[i]);
      return out;
    }
    default: return {};
  }
}

// Immediate dominators over one function's CFG (Cooper, Harvey, Kennedy), by block index.
class Dominators {
 public:
  Dominators(const SpirvModule& m, const Function& f) {
    const size_t n = f.blocks.size();
    std::map<uint32_t, size_t> index;
    for (size_t i = 0; i < n; ++i) index[f.blocks[i].label] = i;
    std::vector<std::vector<size_t>> succ(n), pred(n);
    for (size_t i = 0; i < n; ++i)
      for (uint32_t s : successors(m, f.blocks[i].terminator())) {
        succ[i].push_back(index.at(s));
        pred[index.at(s)].push_back(i);
      }
    // Reverse post-order from the entry (iterative DFS).
    std::vector<size_t> post;
    std::vector<int> state(n, 0);
    std::vector<std::pair<size_t, size_t>> stack = {{0, 0}};
    state[0] = 1;
    while (!stack.empty()) {
      auto& [b, next] = stack.back();
      if (next < succ[b].size()) {
        size_t s = succ[b][next++];
        if (!state[s]) {
          state[s] = 1;
          stack.push_back({s, 0});
        }
      } else {
        post.push_back(b);
        stack.pop_back();
      }
    }
    order_.assign(n, -1);
    for (size_t i = 0; i < post.size(); ++i) order_[post[i]] = int(i);
    idom_.assign(n, -1);
    idom_[0] = 0;
    for (bool changed = true; changed;) {
      changed = false;
      for (auto it = post.rbegin(); it != post.rend(); ++it) {
        size_t b = *it;
        if (b == 0) continue;
        int new_idom = -1;
        for (size_t p : pred[b]) {
          if (idom_[p] < 0) continue;
          new_idom = new_idom < 0 ? int(p) : intersect(int(p), new_idom);
        }
        if (new_idom != idom_[b]) {
          idom_[b] = new_idom;
          changed = true;
        }
      }
    }
    index_ = std::move(index);
  }
  size_t index(uint32_t label) const { return index_.at(label); }
  bool reachable(size_t b) const { return idom_[b] >= 0; }
  bool dominates(size_t a, size_t b) const {
    if (!reachable(a) || !reachable(b)) return false;
    while (true) {
      if (a == b) return true;
      if (b == 0) return false;
      b = size_t(idom_[b]);
    }
  }
  size_t depth(size_t b) const {
    size_t d = 0;
    while (b != 0 && reachable(b)) {
      b = size_t(idom_[b]);
      ++d;
    }
    return d;
  }

 private:
  int intersect(int a, int b) const {
    while (a != b) {
      while (order_[a] < order_[b]) a = idom_[a];
      while (order_[b] < order_[a]) b = idom_[b];
    }
    return a;
  }
  std::vector<int> order_, idom_;
  std::map<uint32_t, size_t> index_;
};

// Shared edit helpers for one module.
class Editor {
 public:
  explicit Editor(SpirvModule& m) : m_(m) {}
  uint32_t undef(uint32_t type) {
    auto it = undefs_.find(type);
    if (it != undefs_.end()) return it->second;
    uint32_t id = m_.allocate_id();
    m_.insert_in_section(Section::global, Instruction(Op::OpUndef, {type, id}));
    return undefs_[type] = id;
  }
  Instruction return_from(const Function& f) {
    uint32_t type = f.head[0].operands[0];
    const Instruction* t = m_.definition(type);
    if (t && t->opcode == Op::OpTypeVoid) return Instruction(Op::OpReturn, {});
    return Instruction(Op::OpReturnValue, {m_.constant_null(type)});
  }
  // A new edge pred -> target: phis of target get an undefined value for it; a target
  // that used to be unreachable (OpUnreachable) returns instead.
  void add_edge(Function& f, Block& target, uint32_t pred) {
    for (Instruction& phi : target.body) {
      if (phi.opcode != Op::OpPhi) break;
      phi.operands.push_back(undef(phi.operands[0]));
      phi.operands.push_back(pred);
    }
    if (target.body.back().opcode == Op::OpUnreachable) target.body.back() = return_from(f);
  }
  SpirvModule& module() { return m_; }

 private:
  SpirvModule& m_;
  std::map<uint32_t, uint32_t> undefs_;
};

bool is_kill(Op op) { return op == Op::OpKill || op == Op::OpTerminateInvocation; }

}  // namespace

bool rewrite_discard_control_flow(SpirvModule& module, std::vector<Instruction>& functions,
                                  const HelperDeclarer& helper_call, std::string* message) {
  (void)message;
  (void)helper_call;  // no wrapper helper needed (loops stay as they are, see below)
  Editor edit(module);
  std::vector<Function> parsed = split_functions(functions);
  for (Function& f : parsed) {
    if (f.blocks.empty()) continue;  // an import declaration
    Dominators dom(module, f);
    // Discards: branch to the innermost enclosing construct's merge, else return.
    for (size_t b = 0; b < f.blocks.size(); ++b) {
      if (!is_kill(f.blocks[b].terminator().opcode)) continue;
      int innermost = -1;
      uint32_t merge_label = 0;
      for (size_t h = 0; h < f.blocks.size(); ++h) {
        const Instruction* merge = f.blocks[h].merge();
        if (!merge || !dom.dominates(h, b)) continue;
        size_t m = dom.index(merge->operands[0]);
        if (m == b || dom.dominates(m, b)) continue;
        if (innermost < 0 || dom.depth(h) > dom.depth(size_t(innermost))) {
          innermost = int(h);
          merge_label = merge->operands[0];
        }
      }
      if (innermost < 0) {
        f.blocks[b].body.back() = edit.return_from(f);
      } else {
        f.blocks[b].body.back() = Instruction(Op::OpBranch, {merge_label});
        edit.add_edge(f, f.blocks[dom.index(merge_label)], f.blocks[b].label);
      }
    }
    // Loops are left as they are: a discarded, demoted or uncovered lane keeps iterating
    // by its own condition, as in llvmpipe 22.3, whose loop ends when the exec mask of the
    // whole SIMD vector is empty, coverage not taken into account (lp_exec_endloop); a
    // loop no lane leaves ends at lavapipe's loop limit in both stages.
  }
  functions = join_functions(parsed);
  module.invalidate();
  return true;
}

namespace {

// The pointer operand of a store or atomic that may write memory other lanes can see.
// `locals` holds the function-scope variables of the bodies being rewritten: the
// rewriter's own argument temporaries are not in the module's definition map yet, and
// guarding their stores would leave a helper lane's derivative or gradient argument
// unwritten (and split an OpSampledImage from its sample).
bool writes_visible_memory(const SpirvModule& m, const std::unordered_set<uint32_t>& locals, const Instruction& inst) {
  uint32_t pointer = 0;
  switch (inst.opcode) {
    case Op::OpImageWrite: return true;
    case Op::OpStore:
    case Op::OpAtomicStore: pointer = inst.operands[0]; break;
    case Op::OpAtomicExchange:
    case Op::OpAtomicCompareExchange:
    case Op::OpAtomicCompareExchangeWeak:
    case Op::OpAtomicIIncrement:
    case Op::OpAtomicIDecrement:
    case Op::OpAtomicIAdd:
    case Op::OpAtomicISub:
    case Op::OpAtomicSMin:
    case Op::OpAtomicUMin:
    case Op::OpAtomicSMax:
    case Op::OpAtomicUMax:
    case Op::OpAtomicAnd:
    case Op::OpAtomicOr:
    case Op::OpAtomicXor:
    case Op::OpAtomicFlagTestAndSet:
    case Op::OpAtomicFMinEXT:
    case Op::OpAtomicFMaxEXT:
    case Op::OpAtomicFAddEXT: pointer = inst.operands[2]; break;
    case Op::OpAtomicFlagClear: pointer = inst.operands[0]; break;
    default: return false;
  }
  if (locals.count(pointer)) return false;
  const Instruction* def = m.definition(pointer);
  const Instruction* type = def ? m.definition(def->result_type()) : nullptr;
  if (!type || type->opcode != Op::OpTypePointer) return true;  // be safe: guard it
  switch (spv::StorageClass(type->operands[1])) {
    case spv::StorageClass::Function:
    case spv::StorageClass::Private:
    case spv::StorageClass::Workgroup: return false;
    default: return true;
  }
}

// Instructions whose operand 2 is a sampled image (OpSampledImage results must be used
// in the block that defines them).
bool consumes_sampled_image(Op op) {
  switch (op) {
    case Op::OpImageSampleImplicitLod:
    case Op::OpImageSampleExplicitLod:
    case Op::OpImageSampleDrefImplicitLod:
    case Op::OpImageSampleDrefExplicitLod:
    case Op::OpImageSampleProjImplicitLod:
    case Op::OpImageSampleProjExplicitLod:
    case Op::OpImageSampleProjDrefImplicitLod:
    case Op::OpImageSampleProjDrefExplicitLod:
    case Op::OpImageGather:
    case Op::OpImageDrefGather:
    case Op::OpImageQueryLod:
    case Op::OpImage:
    case Op::OpImageSparseSampleImplicitLod:
    case Op::OpImageSparseSampleExplicitLod:
    case Op::OpImageSparseSampleDrefImplicitLod:
    case Op::OpImageSparseSampleDrefExplicitLod:
    case Op::OpImageSparseGather:
    case Op::OpImageSparseDrefGather: return true;
    default: return false;
  }
}

}  // namespace

bool suppress_helper_side_effects(SpirvModule& module, std::vector<Instruction>& functions,
                                  const HelperDeclarer& helper_call, std::string* message) {
  Editor edit(module);
  std::unordered_set<uint32_t> locals;
  for (const Instruction& inst : functions)
    if (inst.opcode == Op::OpVariable && spv::StorageClass(inst.operands[2]) == spv::StorageClass::Function)
      locals.insert(inst.operands[1]);
  std::vector<Function> parsed = split_functions(functions);
  const uint32_t bool_type = module.type_bool();
  for (Function& f : parsed) {
    for (size_t b = 0; b < f.blocks.size(); ++b) {
      size_t k = 0;
      while (k < f.blocks[b].body.size() && !writes_visible_memory(module, locals, f.blocks[b].body[k])) ++k;
      if (k == f.blocks[b].body.size()) continue;
      if (f.blocks[b].merge() && f.blocks[b].merge()->opcode == Op::OpLoopMerge) {
        *message = "unsupported: buffer/image write or atomic in a loop header block";
        return false;
      }
      // b: [..., helper?, branch] -> do: [write, branch after] -> after: [phi?, rest]
      const uint32_t first_label = f.blocks[b].label;
      const uint32_t do_label = module.allocate_id(), after_label = module.allocate_id();
      Instruction write = f.blocks[b].body[k];
      std::vector<Instruction> rest(f.blocks[b].body.begin() + long(k) + 1, f.blocks[b].body.end());
      std::vector<Instruction>& first = f.blocks[b].body;
      first.resize(k);
      uint32_t helper = module.allocate_id();
      first.push_back(Instruction(Op::OpFunctionCall, {bool_type, helper, helper_call("pom_is_helper")}));
      first.push_back(Instruction(Op::OpSelectionMerge, {after_label, uint32_t(spv::SelectionControlMask::MaskNone)}));
      first.push_back(Instruction(Op::OpBranchConditional, {helper, after_label, do_label}));
      // Phis elsewhere that named b as the predecessor now see the last part.
      for (Block& other : f.blocks)
        for (Instruction& phi : other.body) {
          if (phi.opcode != Op::OpPhi) break;
          for (size_t i = 3; i < phi.operands.size(); i += 2)
            if (phi.operands[i] == first_label) phi.operands[i] = after_label;
        }
      std::vector<Instruction> after;
      if (write.has_result_id()) {
        uint32_t original = write.operands[1], written = module.allocate_id();
        write.operands[1] = written;
        after.push_back(Instruction(
            Op::OpPhi, {write.operands[0], original, written, do_label, edit.undef(write.operands[0]), first_label}));
      }
      // OpSampledImage results defined before the write and used after it: define them
      // again in the after block (SPIR-V requires definition and use in one block).
      std::map<uint32_t, uint32_t> reissued;
      for (Instruction& inst : rest) {
        if (!consumes_sampled_image(inst.opcode) || inst.operands.size() < 3) continue;
        const uint32_t used = inst.operands[2];
        auto done = reissued.find(used);
        if (done == reissued.end()) {
          auto def = std::find_if(first.begin(), first.end(), [&](const Instruction& i) {
            return i.opcode == Op::OpSampledImage && i.operands[1] == used;
          });
          if (def == first.end()) continue;
          Instruction copy = *def;
          copy.operands[1] = module.allocate_id();
          after.push_back(copy);
          done = reissued.emplace(used, copy.operands[1]).first;
        }
        inst.operands[2] = done->second;
      }
      after.insert(after.end(), rest.begin(), rest.end());
      Block do_block{do_label, {write, Instruction(Op::OpBranch, {after_label})}};
      Block after_block{after_label, std::move(after)};
      f.blocks.insert(f.blocks.begin() + long(b) + 1, {do_block, after_block});
      ++b;  // the loop continues with the after block
    }
  }
  functions = join_functions(parsed);
  module.invalidate();
  return true;
}

}  // namespace pom::shader
