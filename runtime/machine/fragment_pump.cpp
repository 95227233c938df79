// The fragment machine's pump (FragmentMachine::run, fragment_machine.h): pushes a
// distributor pass into the primitive rings between submits and records rounds of
// rasterizer (+ texture gather) -> the app's shader -> fragment processor
// until everything is drained (DESIGN.md section 2, "Pumps the rings"). Progress is
// judged between submits from the rings' positions and the kernels' work counters
// (never the stall counters, which rise in rounds that move nothing): a submit that
// changes none of them can never be followed by one that does, so the run stops with an
// error instead of hanging.
#include <algorithm>
#include <cassert>
#include <cstring>
#include <sstream>

#include "common/clock.h"
#include "common/log.h"
#include "machine/fragment_machine.h"
#include "records/quad_records.h"
#include "records/texture_records.h"

namespace pom::machine {

namespace rec = pom::records;

namespace {

constexpr uint32_t kMaxSubmits = 1u << 22;  // a safety net only: no-progress detection comes first

// Rounds recorded into submit `submit` of a run: one at first, doubling up to `most`.
// Most runs (a draw or a few) drain within a round or two, and a submit costs less than a
// round; the rounds of a submit after one that moved nothing cost only their empty
// indirect dispatches (records/schedule_records.h), so a large run's doubling overshoots
// cheaply. (Measured at n = 4, steady state: first submits of 1, 2 and 16 rounds gave
// geometric means of 32.7x, 37.2x and 35.0x over the scenes.)
uint32_t rounds_in_submit(uint32_t submit, uint32_t most) {
  constexpr uint32_t kFirstSubmitRounds = 1;
  return std::min(most, kFirstSubmitRounds << std::min(submit, 16u));
}

// Calls f(source, destination) for every ring of a network.
template <typename F>
void for_each_ring(const rings::RingNetwork& net, F&& f) {
  for (uint32_t s = 0; s < net.spec().sources; ++s)
    for (uint32_t d = 0; d < net.spec().destinations; ++d) f(s, d);
}

// Ring positions of every ring of a network (progress and idleness are read from them).
void append_positions(const rings::RingNetwork& net, const uint32_t* words, std::vector<uint32_t>* out) {
  for_each_ring(net, [&](uint32_t s, uint32_t d) {
    const uint32_t* ring = words + net.ring_offset(s, d);
    out->push_back(ring[rec::kRingWordWrite]);
    out->push_back(ring[rec::kRingWordRead]);
  });
}

RingFill ring_fill(const rings::RingNetwork& net, const uint32_t* words) {
  RingFill fill;
  fill.capacity = net.capacity();
  uint64_t sum = 0;
  for_each_ring(net, [&](uint32_t s, uint32_t d) {
    const uint32_t mark = words[net.ring_offset(s, d) + rec::kRingWordHighWater];
    fill.high_water = std::max(fill.high_water, mark);
    sum += mark;
    ++fill.rings;
  });
  fill.mean_high_water = fill.rings ? double(sum) / fill.rings : 0.0;
  return fill;
}

bool network_empty(const rings::RingNetwork& net, const uint32_t* words) {
  bool empty = true;
  for_each_ring(net, [&](uint32_t s, uint32_t d) { empty = empty && net.occupancy(words, s, d) == 0; });
  return empty;
}

// Cursor words of `units` blocks of `block` words, all but the stall counter.
void append_cursors(const uint32_t* words, uint32_t units, uint32_t block, uint32_t stall_word,
                    std::vector<uint32_t>* out) {
  for (uint32_t u = 0; u < units; ++u)
    for (uint32_t w = 0; w < block; ++w)
      if (w != stall_word) out->push_back(words[u * block + w]);
}

// What the shaded records and the fragment processor need of a shader's outputs: every
// attachment the shader writes takes that kind of value (floats for UNORM, sRGB and float
// formats, integers for R32_UINT); a location the shader does not write leaves zeros
// (the state's write mask keeps such an attachment unchanged where llvmpipe does).
std::string unsupported_output(const shader::FragmentOutputLayout& out, const FramebufferLayout& fb) {
  if (out.pixel_words < 4 * out.color_locations + 1 || out.depth_word >= out.pixel_words ||
      out.status_word >= out.pixel_words || out.sample_mask_word >= out.pixel_words)
    return "inconsistent FragmentOutputLayout";
  for (uint32_t c = 0; c < fb.color_count && c < out.color_locations; ++c) {
    if ((out.color_declared & (1u << c)) == 0) continue;
    const bool integer = fb.color_format[c] == rec::kColorFormatR32UI;
    const shader::ScalarKind kind = out.color_kind[c];
    if (integer ? (kind != shader::ScalarKind::u32 && kind != shader::ScalarKind::i32) : kind != shader::ScalarKind::f32)
      return "colour location " + std::to_string(c) + " does not match its attachment's format (" +
             (integer ? "an integer" : "a float") + " output needed)";
  }
  return "";
}

}  // namespace

const char* kernel_name(uint32_t kernel) {
  static const char* const kNames[kKernelCount] = {"rasterizer", "shader", "fragment_processor"};
  return kernel < kKernelCount ? kNames[kernel] : "unknown";
}

// Every kernel's full dispatch and no progress yet (schedule_records.h), before a submit.
void FragmentMachine::reset_schedule() {
  const uint32_t n = config_.pipelines;
  uint32_t* s = schedule_.words();
  std::memset(s, 0, 4 * rec::kScheduleWords);
  // A workgroup per unit in every kernel: rasterizer (and gather), fragment processor.
  const uint32_t groups[rec::kScheduleDispatches] = {n, n};
  for (uint32_t k = 0; k < rec::kScheduleDispatches; ++k) {
    s[3 * k] = groups[k];
    s[3 * k + 1] = 1;
    s[3 * k + 2] = 1;
  }
}

void FragmentMachine::reset_pass(uint32_t first_rasterizer) {
  prim_net_.initialize(prim_rings_.words());
  raster_net_.initialize(raster_rings_.words());
  frag_net_.initialize(frag_rings_.words());
  // Wrapper quads at 0 have no fragment-ring entry (records/texture_records.h).
  for (const gpu::HostBuffer* b :
       {&raster_cursors_, &texture_cursors_, &fragment_cursors_, &wrapper_quads_, &fragment_sources_})
    std::memset(b->mapped, 0, size_t(b->size));
  std::memset(wrapper_params_.words() + rec::kParamsTexelRequests, 0, sizeof(uint32_t) * config_.pipelines);
  uint32_t* fc = fragment_cursors_.words();
  for (uint32_t f = 0; f < config_.pipelines; ++f) fc[f * rec::kFragmentCursorWords + rec::kFragWordListen] = first_rasterizer;
  uint32_t* d = dispatch_.words();
  d[0] = 0;  // groups_x: raised by texture_gather
  d[1] = 1;
  d[2] = 1;
  d[rec::kDispatchWordSlots] = 0;  // handed out by texture_gather
}

void FragmentMachine::record_round(VkCommandBuffer cmd, const TextureShader& shader) const {
  const gpu::DeviceContext& ctx = *ctx_;
  const uint32_t n = config_.pipelines;
  // A shader sampling cube maps needs llvmpipe's SIMD quad pairs (FragmentOutputLayout).
  const uint32_t pairs = shader.output.simd_quad_pairs ? 1u : 0u;
  const uint32_t raster_push[kRasterPushWords] = {n,           1u,
                                                 prim_net_.ring_words(), raster_net_.ring_words(),
                                                 config_.width,          config_.height,
                                                 pairs,                  config_.batch_quads,
                                                 packet_count_,          frag_net_.ring_words(),
                                                 units_reciprocal_bits()};
  // Indirect: the schedule ends the submit's rounds once one moves nothing (reset_schedule).
  const auto args = [](uint32_t word) { return VkDeviceSize(4) * word; };
  // One workgroup per rasterizer, which then gathers its texture processor's quads and
  // takes their fragment-ring entries; the barrier also makes the shader's dispatch count
  // readable as an indirect argument.
  gpu::record_dispatch_indirect(ctx, cmd, raster_, VK_NULL_HANDLE, raster_push, schedule_.buffer,
                                args(rec::kScheduleRasterizer));
  gpu::record_compute_barrier(ctx, cmd);
  timer_.mark(cmd, kKernelRasterizer);

  // The shader writes each quad's shaded record into its entry.
  ctx.vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, shader.pipeline);
  if (shader.bind_app_resources) shader.bind_app_resources(cmd);
  ctx.vk.CmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, shader.layout, shader.layer_set, 1, &layer_set_, 0,
                               nullptr);
  ctx.vk.CmdDispatchIndirect(cmd, dispatch_.buffer, 0);
  gpu::record_compute_barrier(ctx, cmd);
  timer_.mark(cmd, kKernelShader);

  const uint32_t fragment_push[kFragmentPushWords] = {n, frag_net_.ring_words(), config_.width, config_.height,
                                                      state_count_, units_reciprocal_bits()};
  gpu::record_dispatch_indirect(ctx, cmd, fragment_, fragment_pipeline_, fragment_push, schedule_.buffer,
                                args(rec::kScheduleFragment));
  gpu::record_compute_barrier(ctx, cmd);
  timer_.mark(cmd, kKernelFragmentProcessor);
}

bool FragmentMachine::push_streams(const distribution::Distributor& work, const PassWork& pass,
                                   std::vector<size_t>* next, uint64_t* pushed) const {
  bool all = true;
  for (uint32_t r = 0; r < config_.pipelines; ++r) {
    const uint32_t* data = work.stream(r).data();
    const std::vector<uint32_t>& offsets = pass.record_offsets[r];
    size_t& at = (*next)[r];
    while (at < offsets.size()) {
      const uint32_t* record = data + offsets[at];
      // Sizes were checked against the entry size by scan_pass: false means full.
      if (!prim_net_.push_record(prim_rings_.words(), 0, r, record, rec::pom_header_size(record[0]))) break;
      ++at;
      ++*pushed;
    }
    all = all && at == offsets.size();
  }
  return all;
}

bool FragmentMachine::drained() const {
  if (!network_empty(prim_net_, prim_rings_.words()) || !network_empty(raster_net_, raster_rings_.words()) ||
      !network_empty(frag_net_, frag_rings_.words()))
    return false;
  const uint32_t* fc = fragment_cursors_.words();
  for (uint32_t u = 0; u < config_.pipelines; ++u) {
    if (fc[u * rec::kFragmentCursorWords + rec::kFragWordBarrier] != 0 ||
        fc[u * rec::kFragmentCursorWords + rec::kFragWordEndOfPass] != 1)
      return false;
  }
  return true;
}

std::vector<uint32_t> FragmentMachine::progress_signature(uint64_t pushed) const {
  std::vector<uint32_t> s{static_cast<uint32_t>(pushed), static_cast<uint32_t>(pushed >> 32)};
  append_positions(prim_net_, prim_rings_.words(), &s);
  append_positions(raster_net_, raster_rings_.words(), &s);
  append_positions(frag_net_, frag_rings_.words(), &s);
  const uint32_t n = config_.pipelines;
  append_cursors(raster_cursors_.words(), n, rec::kRasterCursorWords, rec::kCursorWordStalls, &s);
  append_cursors(texture_cursors_.words(), n, rec::kTextureCursorWords, rec::kTexWordStalls, &s);
  append_cursors(fragment_cursors_.words(), n, rec::kFragmentCursorWords, rec::kFragWordStalls, &s);
  return s;
}

std::string FragmentMachine::protocol_errors() const {
  std::ostringstream msg;
  const uint32_t* rc = raster_cursors_.words();
  const uint32_t* tc = texture_cursors_.words();
  const uint32_t* fc = fragment_cursors_.words();
  for (uint32_t u = 0; u < config_.pipelines; ++u) {
    const auto report = [&msg, u](const char* unit, const char* what, uint32_t count) {
      if (count) msg << " " << unit << " " << u << ": " << count << " " << what << ";";
    };
    report("rasterizer", "records dropped", rc[u * rec::kRasterCursorWords + rec::kCursorWordDropped]);
    report("texture processor", "records dropped", tc[u * rec::kTextureCursorWords + rec::kTexWordDropped]);
    report("texture processor", "quads naming no packet", tc[u * rec::kTextureCursorWords + rec::kTexWordBadPacket]);
    report("fragment processor", "records dropped", fc[u * rec::kFragmentCursorWords + rec::kFragWordDropped]);
    report("fragment processor", "ordering errors", fc[u * rec::kFragmentCursorWords + rec::kFragWordOrderErrors]);
  }
  return msg.str();
}

void FragmentMachine::collect_stats(FragmentRunStats* stats) const {
  stats->primitive_rings = ring_fill(prim_net_, prim_rings_.words());
  stats->texture_rings = ring_fill(raster_net_, raster_rings_.words());
  stats->fragment_rings = ring_fill(frag_net_, frag_rings_.words());
  stats->units.assign(config_.pipelines, UnitStats{});
  for (uint32_t u = 0; u < config_.pipelines; ++u) {
    const uint32_t* rc = raster_cursors_.words() + u * rec::kRasterCursorWords;
    const uint32_t* tc = texture_cursors_.words() + u * rec::kTextureCursorWords;
    const uint32_t* fc = fragment_cursors_.words() + u * rec::kFragmentCursorWords;
    UnitStats& s = stats->units[u];
    s.primitives = rc[rec::kCursorWordPrimitives];
    s.raster_quads = rc[rec::kCursorWordQuads];
    s.raster_fragments = rc[rec::kCursorWordFragments];
    s.raster_forwarded = rc[rec::kCursorWordForwarded];
    s.raster_stalls = rc[rec::kCursorWordStalls];
    s.batches = tc[rec::kTexWordBatches];
    s.shaded_quads = tc[rec::kTexWordQuads];
    s.shaded_fragments = tc[rec::kTexWordFragments];
    // What the fragment processors received from texture processor u.
    for (uint32_t f = 0; f < config_.pipelines; ++f) {
      const uint32_t* from = fragment_sources_.words() + (uint64_t(f) * config_.pipelines + u) * rec::kFragmentSourceWords;
      s.routed_quads += from[rec::kFragSourceQuads];
      s.routed_fragments += from[rec::kFragSourceFragments];
      s.killed_quads += from[rec::kFragSourceKilled];
    }
    s.texture_broadcasts = tc[rec::kTexWordBroadcasts];
    s.texture_stalls = tc[rec::kTexWordStalls];
    s.merged_quads = fc[rec::kFragWordQuads];
    s.merged_fragments = fc[rec::kFragWordFragments];
    s.passed_fragments = fc[rec::kFragWordPassed];
    s.next_r = fc[rec::kFragWordNextR];
    s.barriers = fc[rec::kFragWordBarriers];
    s.states = fc[rec::kFragWordStates];
    s.fragment_stalls = fc[rec::kFragWordStalls];
    s.texel_requests = wrapper_params_.words()[rec::kParamsTexelRequests + u];
  }
}

VkResult FragmentMachine::run(const distribution::Distributor& work, const TextureShader& shader,
                              const std::vector<FragmentState>& states, FragmentRunStats* stats) {
  if (!ctx_) {
    POM_LOG_ERROR("fragment machine: run() before create()");
    return VK_ERROR_INITIALIZATION_FAILED;
  }
  const uint32_t n = config_.pipelines;
  FragmentRunStats local;
  FragmentRunStats& out = stats ? *stats : local;
  out = FragmentRunStats{};
  std::string problem;
  if (work.rasterizer_count() != n) {
    problem = "the distributor has " + std::to_string(work.rasterizer_count()) + " rasterizers, the machine " +
              std::to_string(n);
  } else if (!shader.pipeline || !shader.layout) {
    problem = "no shader pipeline or layout";
  } else if (states.empty() || states.size() > rec::kFsMaxRunStates) {
    problem = std::to_string(states.size()) + " fragment states in a run (1.." + std::to_string(rec::kFsMaxRunStates) + ")";
  } else {
    problem = unsupported_output(shader.output, layout_);
    for (size_t s = 0; s < states.size() && problem.empty(); ++s) problem = fragment_state_unsupported(states[s], layout_);
  }
  if (problem.empty() && scan_pass(work, config_.max_primitive_words, &out.pass, &problem) &&
      out.pass.end_of_pass != 1) {
    problem = "the streams hold " + std::to_string(out.pass.end_of_pass) +
              " end-of-pass barriers, expected one (begin_pass() .. end_pass())";
  }
  if (!problem.empty()) {
    POM_LOG_ERROR("fragment machine: %s", problem.c_str());
    return VK_ERROR_UNKNOWN;
  }
  const PassWork& pass = out.pass;
  const uint32_t primitive_words = shader.output.primitive_words();
  const uint64_t table_words = uint64_t(std::max(pass.packets, 1u)) * primitive_words;
  if (table_words > UINT32_MAX) {
    POM_LOG_ERROR("fragment machine: primitive table of %llu words", static_cast<unsigned long long>(table_words));
    return VK_ERROR_OUT_OF_DEVICE_MEMORY;
  }
  VkResult r = ensure_primitive_table(static_cast<uint32_t>(table_words));
  if (r != VK_SUCCESS) return r;
  if (!write_primitive_table(work, pass, shader.output, wrapper_primitives_.words(), &problem)) {
    POM_LOG_ERROR("fragment machine: %s", problem.c_str());
    return VK_ERROR_UNKNOWN;
  }
  packet_count_ = pass.packets;
  std::vector<std::vector<uint32_t>> states_words;
  bool dual = false;  // some state blends with the second source: it then goes with every quad
  for (size_t s = 0; s < states.size(); ++s) {
    std::vector<uint32_t> words = encode_fragment_state(states[s], layout_);
    // Read by this run's submits only.
    std::memcpy(state_.words() + rec::kFsWordStates + s * rec::kFsStateStride, words.data(), 4 * words.size());
    dual = dual || (words[rec::kFsWordFlags] & rec::kFsFlagDualSource) != 0;
    states_words.push_back(std::move(words));
  }
  if (dual && !shader.output.dual_source) {
    POM_LOG_ERROR("fragment machine: the state blends with a second source the shader does not write");
    return VK_ERROR_UNKNOWN;
  }
  state_count_ = static_cast<uint32_t>(states.size());
  // The shaded records' colour blocks (fragment_wrapper.h): the attachments, and the
  // second source when the run blends with it.
  wrapper_params_.words()[rec::kParamsAttachments] = layout_.color_count;
  wrapper_params_.words()[rec::kParamsSecondSource] = dual ? 1u : 0u;
  r = select_fragment_pipeline(fragment_specialization(states_words, config_.visualisation));
  if (r != VK_SUCCESS) return r;
  reset_pass(work.first_rasterizer());

  std::vector<size_t> next(n, 0);
  uint64_t pushed = 0;
  std::vector<uint32_t> before;
  bool done = false;
  for (uint32_t submit = 0; submit < kMaxSubmits && !done; ++submit) {
    const bool all_pushed = push_streams(work, pass, &next, &pushed);
    if (all_pushed && drained()) {
      done = true;
      break;
    }
    std::vector<uint32_t> now = progress_signature(pushed);
    if (submit > 0 && now == before) {
      POM_LOG_ERROR("fragment machine: no progress in a whole submit after %u rounds (%llu of the pass's records "
                    "pushed): the rings are deadlocked",
                    out.rounds, static_cast<unsigned long long>(pushed));
      return VK_ERROR_UNKNOWN;
    }
    before = std::move(now);
    const uint64_t submit_start = wall_ns();
    reset_schedule();
    r = runner_.begin();
    if (r != VK_SUCCESS) return r;
    timer_.begin(runner_.cmd());
    const uint32_t rounds = rounds_in_submit(submit, config_.rounds_per_submit);
    for (uint32_t round = 0; round < rounds; ++round) record_round(runner_.cmd(), shader);
    gpu::record_host_barrier(*ctx_, runner_.cmd());
    r = runner_.submit_and_wait();
    if (r == VK_SUCCESS) r = timer_.collect(&out.kernel_ns);
    if (r != VK_SUCCESS) return r;
    out.submit_ns += wall_ns() - submit_start;
    out.rounds += schedule_.words()[rec::kScheduleRoundsRun];  // of the `rounds` recorded
    ++out.submits;
  }
  collect_stats(&out);
  const std::vector<std::string> damaged = check_rings();
  for (const std::string& line : damaged) POM_LOG_ERROR("fragment machine: %s", line.c_str());
  const std::string errors = protocol_errors();
  if (!errors.empty()) POM_LOG_ERROR("fragment machine:%s", errors.c_str());
  if (!done) POM_LOG_ERROR("fragment machine: not drained after %u submits", out.submits);
  return done && damaged.empty() && errors.empty() ? VK_SUCCESS : VK_ERROR_UNKNOWN;
}

}  // namespace pom::machine
