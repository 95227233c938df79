// Parallel contexts realised as one command list executed through one queue. The
// sequencer's draw-granular schedule gives the order of the contexts' draws (the order the
// driver renders them in capture mode; in pomegranate mode the executor re-sequences the
// pass's draws at block granularity from `MergedPassInfo`, expansion/parallel_draws.h); the merged list records, inside one
// render pass instance, every draw in that order, each context's state commands
// re-recorded before its draws whenever the context changes. The list is an ordinary
// captured list, so it is replayed to the driver, or planned and rendered by the layer in
// pomegranate mode, like any application command buffer.
//
// The supported shape (anything else: VK_ERROR_FEATURE_NOT_PRESENT, the rule logged):
//  1. a context holds K render pass instances, each begun and ended in its primary
//     command buffer, with one subpass, K the same for every context that has any; the
//     k-th instances of all contexts form the k-th merged pass (add_instance_boundaries()
//     in parallel_program.h made the schedule run them in turn);
//  2. inside it only state commands, draws, vkCmdClearAttachments and parallel API
//     commands (no vkCmdExecuteCommands, vkCmdNextSubpass, queries, barriers, ...);
//  3. parallel API commands lie inside the render pass instance, never in a secondary;
//     a context without a render pass instance may hold them only if it holds nothing
//     but state commands besides (a context with no work);
//  4. every context's k-th render pass instance is begun by the same command on the same render pass,
//     framebuffer and render area, or (dynamic rendering) the same attachment views and
//     layouts, render area, layer count and view mask. The begin and end of the first
//     context that has one are used (its load ops and clear values decide); the others'
//     are dropped.
// Commands before a context's first render pass instance run before the first merged
// pass, those between its instances k and k+1 between those merged passes, those after
// its last after the last, context by context in context order: no parallel API command
// lies among them, so no constraint orders them against other contexts.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "parallel/parallel_program.h"
#include "sequencer/sequencer.h"

namespace pom {

class CommandRecorder;

// What the statistics of a merged pass need (runtime/stats: RenderPassRecord::parallel):
// the context of each work command by its position in the merged list, and the
// sequencer's counts.
struct MergedPassInfo {
  uint32_t contexts = 0;
  std::unordered_map<size_t, uint32_t> context_of_command;  // merged-list index -> context
  seq::SequencerStats sequencer;
  // For the block-granular execution in pomegranate mode (render_pass_executor.cpp): the
  // program (work operations of one block each: the draw-granular schedule that ordered
  // the list), and for each work command of the list its context's work operation.
  struct WorkRef {
    uint32_t ctx = 0;
    uint32_t work = 0;  // ordinal among the context's work operations
    uint32_t op = 0;    // index in program.contexts[ctx]
  };
  seq::ParallelProgram program;
  std::unordered_map<size_t, WorkRef> work_of_command;  // merged-list index -> its work op
};

// Appends the merged list of `contexts` (context c is contexts[c], `built` made from
// them) in the order of `schedule` to `out`, an empty recorder. Returns VK_SUCCESS,
// VK_ERROR_FEATURE_NOT_PRESENT with `broken_rule` set, or VK_ERROR_OUT_OF_HOST_MEMORY.
VkResult merge_parallel_contexts(const std::vector<const CommandRecorder*>& contexts,
                                 const ParallelProgramFromCommands& built, const seq::Resolution& resolution,
                                 const seq::Schedule& schedule, CommandRecorder* out, std::string* broken_rule,
                                 MergedPassInfo* info = nullptr);

}  // namespace pom
