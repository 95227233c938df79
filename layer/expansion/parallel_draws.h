// The block-granular schedule of a parallel submit's merged pass in pomegranate mode
// (paper 4.2). The merged list was ordered at draw granularity when the batch was
// submitted (layer/parallel/merged_pass.h); in pomegranate mode each context's geometry
// unit then cuts its draws into blocks (geometry/context_geometry.h), and the sequencer
// runs again on the same program with each draw's real block count, a context yielding
// after one NextR per rasterizer (POMEGRANATE_PIPELINES blocks). The executed order of
// blocks is what the pass's distributor is fed, and what the statistics report
// ("parallel"."order").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/settings.h"
#include "expansion/render_pass_plan.h"
#include "parallel/merged_pass.h"
#include "sequencer/sequencer.h"

namespace pom::expansion {

// Empty when the pass's draws can run per context at block granularity, else why not
// (the pass then runs its merged draws in list order, at draw granularity).
std::string block_granular_refusal(const RenderPassPlan& plan, const MergedPassInfo& info, const Settings& settings);

// Each planned draw's work operation (plan.draws[k] -> info.work_of_command); only valid
// where block_granular_refusal() is empty.
std::vector<MergedPassInfo::WorkRef> work_of_draws(const RenderPassPlan& plan, const MergedPassInfo& info);

struct BlockSchedule {
  std::string error;  // empty on success
  std::vector<seq::ExecutedBlocks> executed;
  std::vector<uint32_t> draw_of_run;  // plan.draws index of each executed run
  seq::SequencerStats stats;
};

// The sequencer over info.program with plan draw k holding blocks_of_draw[k] blocks
// (work operations no planned draw stands for hold none).
BlockSchedule schedule_blocks(const MergedPassInfo& info, const std::vector<MergedPassInfo::WorkRef>& work,
                              const std::vector<uint32_t>& blocks_of_draw, uint32_t pipelines);

}  // namespace pom::expansion
