// The draws of one render pass the layer renders (render_pass_executor.h, step 2): each
// draw call's vertex shading (compute; up to 256 draw calls in one submit), the
// CPU geometry stage and the distributor, and the fragment machine's runs, with the
// pass's mid-pass clears and queries in API order.
// Consecutive draws with the same pipeline, resources and fragment state share one
// distributor pass and one machine run (the paper's geometry stream does not stop between
// draws; the NextR chain keeps them in order). A parallel submit's merged pass runs each
// context's geometry on its own thread and feeds the contexts' blocks in the order the
// sequencer chooses (context_geometry.h, parallel_draws.h, docs/parallel-api.md).
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "distribution/distributor.h"
#include "distribution/architecture.h"
#include "expansion/draw_translation.h"
#include "expansion/pass_attachments.h"
#include "expansion/query_results.h"
#include "expansion/render_pass_plan.h"
#include "geometry/geometry_stage.h"
#include "machine/fragment_machine.h"
#include "stats/render_statistics.h"

namespace pom {
struct DeviceState;
struct MergedPassInfo;  // parallel/merged_pass.h
}

namespace pom::expansion {

class PomegranateDevice;
struct TranslatedPipeline;

// The draw's pipeline translated for its vertex input and the pass's samplers (cached by
// the device).
const TranslatedPipeline& translated(PomegranateDevice& pd, const RenderPassPlan& plan, const PlannedDraw& d);

class PassDrawLoop {
 public:
  PassDrawLoop(DeviceState& device, PomegranateDevice& pd, const RenderPassPlan& plan, machine::FragmentMachine& m,
               const std::vector<MirroredAttachment>& attachments, const MergedPassInfo* merged_pass);

  // Renders every draw, clear and query of the pass into the machine's fragment memory.
  // VK_SUCCESS with *unsupported set: the pass must go to the driver (nothing visible has
  // changed). A failure after a mid-pass clear stored into the attachments cannot fall
  // back and is an error.
  VkResult run(std::string* unsupported);

  // After run(): the pass's statistics (all but the display traffic and the indices the
  // statistics assign), and the query results to write after the display.
  stats::RenderPassRecord& record() { return record_; }
  const std::vector<QueryAction>& query_actions() const { return query_actions_; }

 private:
  // The pending machine run: consecutive draws that share it (the same translated
  // fragment stage, fragment layout and app resources), with up to
  // records::kFsMaxRunStates fragment states between which state commands in the streams
  // switch.
  struct PendingRun {
    const TranslatedPipeline* pipeline = nullptr;  // the first draw's (its stage and layout)
    AppResources app;
    std::vector<machine::FragmentState> states;
    std::vector<std::vector<uint32_t>> state_words;  // the encoded states, to compare
    uint32_t current_state = 0;                      // in force in the streams' tails
    uint32_t draws = 0;
  };

  // Each returns with *unsupported_ set when the pass must go to the driver.
  VkResult flush();
  VkResult clears_before(size_t draw);
  VkResult queries_before(size_t draw);
  VkResult join_run(const PlannedDraw& d, const TranslatedPipeline& t, AppResources app);
  VkResult run_serial();
  VkResult run_by_blocks();
  void record_geometry();
  bool stopped() const { return !unsupported_->empty(); }

  DeviceState& device_;
  PomegranateDevice& pd_;
  const RenderPassPlan& plan_;
  machine::FragmentMachine& m_;
  const std::vector<MirroredAttachment>& attachments_;
  const MergedPassInfo* merged_pass_;
  const uint32_t pipelines_;
  std::string* unsupported_ = nullptr;

  geometry::GeometryConfig config_;
  geometry::GeometryStage stage_;
  distribution::Distributor distributor_;
  distribution::NetworkModel network_;
  stats::RenderPassRecord record_;

  PendingRun pending_;
  uint32_t run_index_ = 0;
  size_t next_clear_ = 0;
  bool attachments_written_ = false;  // a mid-pass clear stored into them: no fallback now
  size_t next_query_ = 0;
  std::vector<QueryAction> query_actions_;
  // Occlusion queries begun in the pass; `samples` holds the passed count at the begin.
  std::map<std::pair<VkQueryPool, uint32_t>, QueryAction> active_queries_;
  // The per-context units' counters, which replace the stage's in a block-granular pass.
  geometry::GeometryCounters context_counters_;
  bool by_blocks_ = false;
};

}  // namespace pom::expansion
