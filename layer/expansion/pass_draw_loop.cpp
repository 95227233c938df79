// The draws of one layer-rendered render pass (pass_draw_loop.h).
#include "expansion/pass_draw_loop.h"

#include <algorithm>
#include <cassert>
#include <memory>
#include <system_error>

#include "common/clock.h"
#include "common/log.h"
#include "common/settings.h"
#include "distribution/make_policy.h"
#include "expansion/parallel_draws.h"
#include "expansion/pomegranate_device.h"
#include "geometry/context_geometry.h"
#include "layer_state.h"
#include "parallel/merged_pass.h"
#include "stats/traffic_model.h"

namespace pom::expansion {
namespace {

// Adds one machine run (one draw) to the pass's record.
void add_run(const machine::FragmentRunStats& run, stats::RenderPassRecord* record) {
  for (size_t i = 0; i < run.units.size() && i < record->rasterizers.size(); ++i) {
    const machine::UnitStats& u = run.units[i];
    stats::RasterizerWork& r = record->rasterizers[i];
    r.primitives += u.primitives;
    r.quads += u.raster_quads;
    r.fragments += u.raster_fragments;
    r.stalls += u.raster_stalls;
    stats::TextureWork& t = record->textures[i];
    t.quads += u.shaded_quads;
    t.fragments += u.shaded_fragments;
    t.killed_quads += u.killed_quads;
    t.stalls += u.texture_stalls;
    t.texel_requests += u.texel_requests;
    stats::FragmentWork& f = record->fragments[i];
    f.quads += u.merged_quads;
    f.fragments += u.merged_fragments;
    f.passed += u.passed_fragments;
    f.stalls += u.fragment_stalls;
  }
  record->next_r += run.pass.next_r;
  record->barriers += run.pass.barriers;
  record->state_copies += run.pass.state_copies;
  record->rounds += run.rounds;
  record->submits += run.submits;
  record->time.machine_submit_ns += run.submit_ns;
  for (uint32_t k = 0; k < run.kernel_ns.size(); ++k) record->time.kernel_ns[machine::kernel_name(k)] += run.kernel_ns[k];
  const auto fuller = [](const machine::RingFill& fill, stats::RingFillWork* work) {
    work->rings = fill.rings;
    work->capacity = fill.capacity;
    work->high_water = std::max<uint64_t>(work->high_water, fill.high_water);
    work->mean_high_water = std::max(work->mean_high_water, fill.mean_high_water);
  };
  fuller(run.primitive_rings, &record->primitive_rings);
  fuller(run.texture_rings, &record->texture_rings);
  fuller(run.fragment_rings, &record->fragment_rings);
}

// Adds one distributor pass (one draw) to the pass's ordering counts and network traffic
// in the paper's flits (stats/traffic_model.h, docs/statistics.md).
void add_traffic(const distribution::Distributor& d, const machine::FragmentRunStats& run,
                 const distribution::NetworkModel& network, stats::RenderPassRecord* record) {
  const uint32_t n = d.rasterizer_count();
  stats::TrafficWork& t = record->traffic;
  uint64_t next_r = 0;
  for (uint32_t r = 0; r < n; ++r) {
    const distribution::RasterizerCounters& c = d.counters(r);
    // Vertices stay in the pipeline where the architecture has no geometry network;
    // ordering and state commands reach the other pipelines' rasterizers in every one.
    t.geometry_flits += (network.geometry_to_rasterizer ? c.vertex_flits : 0) + c.next_r_flits + c.state_flits +
                        c.barrier_flits + (network.pre_transform_vertices ? c.pre_transform_flits : 0);
    t.geometry_ring_words += c.ring_words;
    next_r += c.next_r;
    record->chain_next_r += c.chain_next_r;
    record->tile_copies += c.tile_copies;
  }
  t.sequencer_flits += stats::sequencer_flits(next_r, n);
  for (const machine::UnitStats& u : run.units) {
    if (network.texture_to_fragment) t.fragment_flits += uint64_t(u.routed_quads) * stats::kQuadPacketFlits;
    // Ordering and state records a texture processor broadcasts reach all n fragment processors.
    t.fragment_flits += uint64_t(u.texture_broadcasts) * n * stats::kOrderingPacketFlits;
    // Every texel-block request is a request and a 16-texel reply (paper 3.4).
    t.texture_flits += uint64_t(u.texel_requests) * (stats::kTextureRequestFlits + stats::kTextureReplyFlits);
  }
  record->barrier_r += d.barriers_r();
  record->barrier_f += d.barriers_f();
}

// Attributes one draw of a parallel submit's merged pass to its context (statistics):
// the draw, and the primitives the geometry stage assembled while the scope lived.
class ContextWorkScope {
 public:
  ContextWorkScope(const MergedPassInfo* info, size_t command_index, const geometry::GeometryStage& stage,
                   stats::ParallelWork* work)
      : stage_(stage) {
    if (!info) return;
    const auto it = info->context_of_command.find(command_index);
    if (it == info->context_of_command.end() || it->second >= work->per_context.size()) return;
    context_ = &work->per_context[it->second];
    before_ = stage.counters().input_primitives;
  }
  ~ContextWorkScope() {
    if (!context_) return;
    ++context_->draws;
    context_->triangles += stage_.counters().input_primitives - before_;
  }
  ContextWorkScope(const ContextWorkScope&) = delete;
  ContextWorkScope& operator=(const ContextWorkScope&) = delete;

 private:
  const geometry::GeometryStage& stage_;
  stats::ContextWork* context_ = nullptr;
  uint64_t before_ = 0;
};

// Adds a unit's geometry counters into `sum`.
void add_counters(const geometry::GeometryCounters& c, geometry::GeometryCounters* sum) {
  sum->input_primitives += c.input_primitives;
  sum->clipped += c.clipped;
  sum->culled_cull_distance += c.culled_cull_distance;
  sum->culled_clip += c.culled_clip;
  sum->culled_draw_cull += c.culled_draw_cull;
  sum->culled_zero_area += c.culled_zero_area;
  sum->culled_facing += c.culled_facing;
  sum->culled_outside += c.culled_outside;
  sum->setup_primitives += c.setup_primitives;
  sum->subdivided += c.subdivided;
  sum->pieces += c.pieces;
}

std::string geometry_refusal(const geometry::Status& status) {
  return std::string("geometry stage: ") + geometry::status_code_name(status.code) + ": " + status.message;
}

}  // namespace

const TranslatedPipeline& translated(PomegranateDevice& pd, const RenderPassPlan& plan, const PlannedDraw& d) {
  return pd.translate(d.pipeline, shader::VertexInputState{d.state.vertex_bindings, d.state.vertex_attributes},
                      plan.anisotropic_samplers);
}

PassDrawLoop::PassDrawLoop(DeviceState& device, PomegranateDevice& pd, const RenderPassPlan& plan,
                           machine::FragmentMachine& m, const std::vector<MirroredAttachment>& attachments,
                           const MergedPassInfo* merged_pass)
    : device_(device),
      pd_(pd),
      plan_(plan),
      m_(m),
      attachments_(attachments),
      merged_pass_(merged_pass),
      pipelines_(settings().pipelines),
      stage_(config_),
      distributor_(pipelines_, distribution::make_policy(settings().architecture, config_)),
      network_(distribution::network_model(settings().architecture)) {
  if (merged_pass_) {
    record_.parallel.contexts = merged_pass_->contexts;
    record_.parallel.per_context.resize(merged_pass_->contexts);
    record_.parallel.starts = merged_pass_->sequencer.starts;
    record_.parallel.yields = merged_pass_->sequencer.yields;
    record_.parallel.executes = merged_pass_->sequencer.executes;
    record_.parallel.advances = merged_pass_->sequencer.advances;
    record_.parallel.awaits = merged_pass_->sequencer.awaits;
  }
  record_.rasterizers.resize(pipelines_);
  record_.textures.resize(pipelines_);
  record_.fragments.resize(pipelines_);
}

VkResult PassDrawLoop::run(std::string* unsupported) {
  unsupported->clear();
  unsupported_ = unsupported;
  std::string serial_reason = "not a parallel submit's pass";
  if (merged_pass_) serial_reason = block_granular_refusal(plan_, *merged_pass_, settings());
  by_blocks_ = serial_reason.empty();
  if (merged_pass_ && !by_blocks_)
    POM_LOG_INFO("parallel pass at draw granularity through one geometry stage: %s", serial_reason.c_str());
  VkResult r = by_blocks_ ? run_by_blocks() : run_serial();
  if (r == VK_SUCCESS && !stopped()) r = flush();
  if (r == VK_SUCCESS && !stopped()) r = clears_before(plan_.draws.size());
  if (r == VK_SUCCESS && !stopped()) r = queries_before(plan_.draws.size());
  if (r == VK_SUCCESS && !stopped() && !active_queries_.empty())
    *unsupported_ = "a query begun in the render pass is not ended in it";
  if (r == VK_SUCCESS && stopped() && attachments_written_) {
    // The attachments hold part of the pass already: replaying it through the driver
    // would apply that part twice.
    POM_LOG_ERROR("render pass cannot be finished after a mid-pass clear: %s", unsupported_->c_str());
    unsupported_->clear();
    return VK_ERROR_UNKNOWN;
  }
  if (r != VK_SUCCESS || stopped()) return r;
  record_geometry();
  return VK_SUCCESS;
}

VkResult PassDrawLoop::flush() {
  if (pending_.draws == 0) return VK_SUCCESS;
  distributor_.end_pass();
  machine::TextureShader shader;
  const TranslatedPipeline& t = *pending_.pipeline;
  shader.pipeline = t.fragment->pipeline;
  shader.layout = t.fragment->layout;
  shader.layer_set = t.fragment->layer_set;
  shader.output = t.fragment_layout;
  const gpu::DeviceContext* ctx = &pd_.context();
  const ComputeStage* fragment_stage = t.fragment;
  const AppResources* app = &pending_.app;
  shader.bind_app_resources = [ctx, fragment_stage, app](VkCommandBuffer c) {
    record_bind_app_resources(*ctx, c, *fragment_stage, *app);
  };
  machine::FragmentRunStats stats;
  VkResult r;
  {
    ScopedWallTime timed(&record_.time.machine_ns);
    r = m_.run(distributor_, shader, pending_.states, &stats);
  }
  if (r != VK_SUCCESS) {
    *unsupported_ = "the fragment machine failed (" + std::to_string(r) + ", see the log above)";
    return VK_SUCCESS;
  }
  add_run(stats, &record_);
  add_traffic(distributor_, stats, network_, &record_);
  POM_LOG_DEBUG("machine run %u: %u draws, %u primitives set up so far, %u rounds in %u submits", run_index_,
                pending_.draws, static_cast<unsigned>(stage_.counters().setup_primitives), stats.rounds, stats.submits);
  ++run_index_;
  pending_.draws = 0;
  return VK_SUCCESS;
}

// Clears recorded before draw `draw`: the pending run goes first (API order), then the clear.
VkResult PassDrawLoop::clears_before(size_t draw) {
  for (; next_clear_ < plan_.clears.size() && plan_.clears[next_clear_].before_draw <= draw; ++next_clear_) {
    VkResult r = flush();
    if (r != VK_SUCCESS || stopped()) return r;
    r = run_clear(device_, pd_, plan_, attachments_, m_, *plan_.clears[next_clear_].command);
    if (r != VK_SUCCESS) return r;
    attachments_written_ = true;
  }
  return VK_SUCCESS;
}

// Query commands recorded before draw `draw`: the pending run goes first, so that an
// occlusion query counts exactly the samples passed between its begin and its end. The
// results are written after the pass (query_results.h).
VkResult PassDrawLoop::queries_before(size_t draw) {
  for (; next_query_ < plan_.queries.size() && plan_.queries[next_query_].before_draw <= draw; ++next_query_) {
    const VkResult r = flush();
    if (r != VK_SUCCESS || stopped()) return r;
    const CommandHeader& c = *plan_.queries[next_query_].command;
    uint64_t passed = 0;
    for (const stats::FragmentWork& f : record_.fragments) passed += f.passed;
    if (c.type == CmdType::CmdBeginQuery) {
      const auto& begin = static_cast<const CmdBeginQuery&>(c);
      active_queries_[{begin.queryPool, begin.query}] = {&c, begin.flags, passed};
    } else if (c.type == CmdType::CmdEndQuery) {
      const auto& end = static_cast<const CmdEndQuery&>(c);
      const auto it = active_queries_.find({end.queryPool, end.query});
      if (it == active_queries_.end()) {
        *unsupported_ = "vkCmdEndQuery of a query not begun in the render pass";
        return VK_SUCCESS;
      }
      query_actions_.push_back({&c, it->second.flags, passed - it->second.samples});
      active_queries_.erase(it);
    } else {
      query_actions_.push_back({&c, 0, 0});  // a timestamp
    }
  }
  return VK_SUCCESS;
}

// Makes draw `d` part of the pending machine run: the same run while the fragment stage,
// its layout and the resources stay the same and the run has room for the draw's
// fragment state (a state command then selects it), else the pending run is flushed and
// a new one begins.
VkResult PassDrawLoop::join_run(const PlannedDraw& d, const TranslatedPipeline& t, AppResources app) {
  machine::FragmentState fragment_state = fragment_state_of(plan_, d);
  std::vector<uint32_t> fragment_words = machine::encode_fragment_state(fragment_state, m_.framebuffer());
  size_t state = pending_.state_words.size();
  if (pending_.draws) {
    state = std::find(pending_.state_words.begin(), pending_.state_words.end(), fragment_words) -
            pending_.state_words.begin();
    const bool same_shader = pending_.pipeline->fragment == t.fragment &&
                             pending_.pipeline->fragment_layout == t.fragment_layout && pending_.app == app;
    if (!same_shader || (state == pending_.states.size() && state >= records::kFsMaxRunStates)) {
      const VkResult flushed = flush();
      if (flushed != VK_SUCCESS || stopped()) return flushed;
    }
  }
  if (pending_.draws == 0) {
    distributor_.begin_pass();
    pending_.pipeline = &t;
    pending_.app = std::move(app);
    pending_.states.clear();
    pending_.state_words.clear();
    pending_.current_state = 0;
    state = 0;
  }
  if (state == pending_.states.size()) {
    pending_.states.push_back(fragment_state);
    pending_.state_words.push_back(std::move(fragment_words));
  }
  if (state != pending_.current_state) {
    const uint32_t index = static_cast<uint32_t>(state);
    // Cannot fail: one payload word, no bracket.
    const bool broadcast = distributor_.broadcast_state(records::kStateFragmentState, &index, 1);
    assert(broadcast);
    (void)broadcast;
    pending_.current_state = index;
  }
  ++pending_.draws;
  return VK_SUCCESS;
}

// The draws in list order through the pass's one geometry stage, in chunks: the vertex
// shading of a chunk's draw calls is recorded into one command buffer and submitted once
// (a submit costs lavapipe a thread hand-off), then each draw goes through the geometry
// stage and the machine. A chunk ends after kShadeChunkCalls calls or kShadeChunkBytes of
// shaded vertices, which bounds the memory held for it.
constexpr size_t kShadeChunkCalls = 256;
constexpr uint64_t kShadeChunkBytes = 64ull << 20;

VkResult PassDrawLoop::run_serial() {
  gpu::CommandRunner& runner = pd_.runner();
  struct ShadedCall {
    VertexDraw vdraw;
    const TranslatedPipeline* t = nullptr;
    ShadedVertices* out = nullptr;
  };
  for (size_t first = 0; first < plan_.draws.size();) {
    // 1. The chunk's calls (indirect ones read back first: that needs the runner), shaded.
    std::vector<std::vector<ShadedCall>> chunk;  // per draw of the chunk
    size_t end = first, calls_in_chunk = 0;
    uint64_t bytes = 0;
    {
      ScopedWallTime timed(&record_.time.vertex_ns);
      for (; end < plan_.draws.size() && (end == first || (calls_in_chunk < kShadeChunkCalls && bytes < kShadeChunkBytes));
           ++end) {
        const PlannedDraw& d = plan_.draws[end];
        std::vector<DrawParameters> calls;
        const VkResult r = resolve_draw_calls(pd_, d.params, &calls);
        if (r != VK_SUCCESS) return r;
        std::vector<ShadedCall>& shaded = chunk.emplace_back();
        const TranslatedPipeline& t = translated(pd_, plan_, d);
        const AppResources app = app_resources_of(d);
        for (uint32_t call = 0; call < calls.size(); ++call) {
          ShadedCall& c = shaded.emplace_back();
          c.vdraw = vertex_draw_of(d, calls[call], app);
          c.vdraw.draw_index = call;  // gl_DrawID of indirect and multi-draws
          c.t = &t;
          bytes += 4ull * c.vdraw.count * c.vdraw.instance_count * t.vertex_layout.stride();
          ++calls_in_chunk;
        }
      }
      VkResult r = runner.begin();
      if (r != VK_SUCCESS) return r;
      size_t slot = 0;
      for (std::vector<ShadedCall>& shaded : chunk)
        for (ShadedCall& c : shaded) {
          c.out = pd_.shaded_vertices(slot++);
          r = c.t->vertex->record(runner.cmd(), c.vdraw, c.out);
          if (r != VK_SUCCESS) return r;  // the runner's next begin() resets the command buffer
        }
      gpu::record_host_barrier(pd_.context(), runner.cmd());
      r = runner.submit_and_wait();
      if (r != VK_SUCCESS) return r;
    }

    // 2. Each draw's clears and queries before it, its geometry and its machine run.
    for (size_t k = first; k < end; ++k) {
      const PlannedDraw& d = plan_.draws[k];
      VkResult r = clears_before(k);
      if (r != VK_SUCCESS || stopped()) return r;
      r = queries_before(k);
      if (r != VK_SUCCESS || stopped()) return r;
      // A parallel submit's pass: the draw's context gets its draw and its primitives.
      ContextWorkScope context_work(merged_pass_, d.command_index, stage_, &record_.parallel);
      for (const ShadedCall& c : chunk[k - first]) {
        const TranslatedPipeline& t = *c.t;
        const VertexDraw& vdraw = c.vdraw;
        r = join_run(d, t, app_resources_of(d));
        if (r != VK_SUCCESS || stopped()) return r;

        const geometry::RasterState raster = raster_state_of(plan_, d, t);
        for (uint32_t instance = 0; instance < vdraw.instance_count && vdraw.count; ++instance) {
          geometry::DrawInput input;
          input.vertices = c.out->vertices() + size_t(instance) * vdraw.count * t.vertex_layout.stride();
          input.vertex_count = vdraw.count;
          input.layout = t.vertex_layout;
          input.topology = topology_of(d.state.topology);
          if (vdraw.indexed) {
            input.index_type = index_type_of(vdraw.index_type);
            input.indices = c.out->indices();
            input.index_count = vdraw.count;
            input.index_positional = true;
            input.primitive_restart = vdraw.primitive_restart;
          }
          const uint64_t geometry_start = wall_ns();
          const geometry::Status status = stage_.run_draw(input, raster, distributor_);
          record_.time.geometry_ns += wall_ns() - geometry_start;
          if (!status.ok()) {
            *unsupported_ = geometry_refusal(status);
            return VK_SUCCESS;
          }
        }
        record_.geometry.vertices += uint64_t(vdraw.count) * vdraw.instance_count;
      }
    }
    first = end;
  }
  return VK_SUCCESS;
}

// A parallel submit's pass: each context's geometry on its own thread, then the contexts'
// blocks in the order the sequencer chooses at block granularity. Vertex shading stays on
// this thread, in list order; each shaded call goes to its context's unit, which runs its
// geometry meanwhile.
VkResult PassDrawLoop::run_by_blocks() {
  gpu::CommandRunner& runner = pd_.runner();
  const std::vector<MergedPassInfo::WorkRef> work = work_of_draws(plan_, *merged_pass_);
  // Declared before the units: they write into it until they are finished.
  std::vector<geometry::DrawGeometry> geometry_of(plan_.draws.size());
  std::vector<std::unique_ptr<geometry::ContextGeometry>> units(merged_pass_->contexts);
  try {
    for (auto& unit : units) unit = std::make_unique<geometry::ContextGeometry>(pipelines_, config_, &geometry_of);
  } catch (const std::system_error& e) {
    // No thread for a unit: nothing is shaded yet, so the pass can still run serially.
    POM_LOG_WARN("parallel pass: no geometry thread per context (%s); the draws run at draw granularity", e.what());
    units.clear();
    by_blocks_ = false;
    return run_serial();
  }
  for (size_t k = 0; k < plan_.draws.size(); ++k) {
    const PlannedDraw& d = plan_.draws[k];
    geometry::ContextGeometry& unit = *units[work[k].ctx];
    std::vector<DrawParameters> calls;
    VkResult r = resolve_draw_calls(pd_, d.params, &calls);
    if (r != VK_SUCCESS) return r;
    const TranslatedPipeline& t = translated(pd_, plan_, d);
    const AppResources app = app_resources_of(d);
    for (uint32_t call = 0; call < calls.size(); ++call) {
      VertexDraw vdraw = vertex_draw_of(d, calls[call], app);
      vdraw.draw_index = call;  // gl_DrawID of indirect and multi-draws
      {
        ScopedWallTime timed(&record_.time.vertex_ns);
        r = t.vertex->shade(runner, vdraw);
      }
      if (r != VK_SUCCESS) return r;
      record_.geometry.vertices += uint64_t(vdraw.count) * vdraw.instance_count;
      if (vdraw.count == 0 || vdraw.instance_count == 0) continue;
      geometry::GeometryCall g;
      g.vertices = unit.spare_vertices();
      const float* shaded = t.vertex->vertices();
      g.vertices.assign(shaded, shaded + size_t(vdraw.instance_count) * vdraw.count * t.vertex_layout.stride());
      g.instance_count = vdraw.instance_count;
      g.input.vertex_count = vdraw.count;
      g.input.layout = t.vertex_layout;
      g.input.topology = topology_of(d.state.topology);
      if (vdraw.indexed) {
        const size_t index_bytes = vdraw.index_type == VK_INDEX_TYPE_UINT32      ? 4
                                   : vdraw.index_type == VK_INDEX_TYPE_UINT8_EXT ? 1
                                                                                 : 2;
        const uint8_t* indices = static_cast<const uint8_t*>(t.vertex->indices());
        g.indices.assign(indices, indices + index_bytes * vdraw.count);
        g.input.index_type = index_type_of(vdraw.index_type);
        g.input.index_count = vdraw.count;
        g.input.index_positional = true;
        g.input.primitive_restart = vdraw.primitive_restart;
      }
      g.raster = raster_state_of(plan_, d, t);
      unit.add_call(static_cast<uint32_t>(k), std::move(g));
    }
    unit.end_draw(static_cast<uint32_t>(k));
  }
  std::vector<uint32_t> blocks_of_draw(plan_.draws.size());
  for (auto& unit : units) {
    unit->finish();
    add_counters(unit->counters(), &context_counters_);
  }
  for (size_t k = 0; k < plan_.draws.size(); ++k) {
    const geometry::Status& status = geometry_of[k].status;
    if (!status.ok()) {
      *unsupported_ = geometry_refusal(status);
      return VK_SUCCESS;
    }
    blocks_of_draw[k] = static_cast<uint32_t>(geometry_of[k].blocks.size());
    stats::ContextWork& w = record_.parallel.per_context[work[k].ctx];
    ++w.draws;
    w.triangles += geometry_of[k].input_primitives;
  }

  const BlockSchedule schedule = schedule_blocks(*merged_pass_, work, blocks_of_draw, pipelines_);
  if (!schedule.error.empty()) {
    POM_LOG_ERROR("parallel pass: %s", schedule.error.c_str());
    return VK_ERROR_UNKNOWN;
  }
  record_.parallel.block_granular = true;
  record_.parallel.starts = schedule.stats.starts;
  record_.parallel.yields = schedule.stats.yields;
  record_.parallel.executes = schedule.stats.executes;
  record_.parallel.advances = schedule.stats.advances;
  record_.parallel.awaits = schedule.stats.awaits;

  // The blocks into the pass's distributor in the sequencer's order; a run of blocks whose
  // pipeline, resources or fragment state differ from the pending run's starts a new
  // machine run, as consecutive draws do in the serial loop.
  for (size_t i = 0; i < schedule.executed.size(); ++i) {
    const seq::ExecutedBlocks& e = schedule.executed[i];
    const uint32_t k = schedule.draw_of_run[i];
    const PlannedDraw& d = plan_.draws[k];
    record_.parallel.order.push_back({e.ctx, e.work, e.first_block, e.blocks});
    const VkResult r = join_run(d, translated(pd_, plan_, d), app_resources_of(d));
    if (r != VK_SUCCESS || stopped()) return r;
    const geometry::DrawGeometry& g = geometry_of[k];
    for (uint32_t b = e.first_block; b < e.first_block + e.blocks; ++b) {
      const geometry::GeometryBlock& block = g.blocks[b];
      distributor_.append_block(block.rasterizer, g.words.data(), g.packets.data() + block.first_packet, block.packets);
    }
  }
  return VK_SUCCESS;
}

void PassDrawLoop::record_geometry() {
  const geometry::GeometryCounters& g = by_blocks_ ? context_counters_ : stage_.counters();
  record_.geometry.draws = plan_.draws.size();
  record_.geometry.input_primitives = g.input_primitives;
  record_.geometry.clipped = g.clipped;
  record_.geometry.culled = g.culled_cull_distance + g.culled_clip + g.culled_draw_cull + g.culled_zero_area +
                            g.culled_facing + g.culled_outside;
  record_.geometry.setup_primitives = g.setup_primitives;
  record_.geometry.subdivided = g.subdivided;
  record_.geometry.pieces = g.pieces;
}

}  // namespace pom::expansion
