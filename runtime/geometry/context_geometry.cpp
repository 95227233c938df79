// One context's geometry unit on its own thread (context_geometry.h).
#include "geometry/context_geometry.h"

#include <cstring>

#include "distribution/pomegranate_policy.h"
#include "records/ring_records.h"

namespace pom::geometry {

ContextGeometry::ContextGeometry(uint32_t rasterizers, const GeometryConfig& config,
                                 std::vector<DrawGeometry>* results)
    : stage_(config),
      distributor_(rasterizers, std::make_unique<distribution::PomegranatePolicy>(config)),
      results_(results) {
  distributor_.set_packet_log(&log_);
  thread_ = std::thread([this] { run(); });
}

ContextGeometry::~ContextGeometry() { finish(); }

void ContextGeometry::add_call(uint32_t slot, GeometryCall call) {
  Job job;
  job.slot = slot;
  job.call = std::move(call);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  wake_.notify_one();
}

std::vector<float> ContextGeometry::spare_vertices() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (spare_.empty()) return {};
  std::vector<float> v = std::move(spare_.back());
  spare_.pop_back();
  return v;
}

void ContextGeometry::end_draw(uint32_t slot) {
  Job job;
  job.slot = slot;
  job.end = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  wake_.notify_one();
}

void ContextGeometry::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void ContextGeometry::run() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return closing_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // closing, and all queued work done
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    process(job);
    if (job.call.vertices.capacity() == 0) continue;
    job.call.vertices.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    // A few are enough: the submitting thread is at most a few calls ahead.
    if (spare_.size() < 4) spare_.push_back(std::move(job.call.vertices));
  }
}

void ContextGeometry::process(Job& job) {
  DrawGeometry& out = (*results_)[job.slot];
  if (job.slot != open_slot_) {
    // A new draw: a new pass of the unit's own distributor, so that the draw's blocks
    // start fresh (the policy keeps its round-robin position).
    distributor_.begin_pass();
    log_.clear();
    open_slot_ = job.slot;
  }
  if (job.end) {
    close_draw(job.slot);
    return;
  }
  if (!out.status.ok()) return;  // the draw already failed: the pass falls back
  GeometryCall& call = job.call;
  DrawInput input = call.input;
  if (!call.indices.empty()) input.indices = call.indices.data();
  const size_t instance_floats = size_t(input.vertex_count) * input.layout.stride();
  const uint64_t before = stage_.counters().input_primitives;
  for (uint32_t instance = 0; instance < call.instance_count && input.vertex_count; ++instance) {
    input.vertices = call.vertices.data() + instance * instance_floats;
    Status status = stage_.run_draw(input, call.raster, distributor_);
    if (!status.ok()) {
      out.status = std::move(status);
      break;
    }
  }
  out.input_primitives += stage_.counters().input_primitives - before;
}

void ContextGeometry::close_draw(uint32_t slot) {
  DrawGeometry& out = (*results_)[slot];
  open_slot_ = UINT32_MAX;
  if (!out.status.ok()) return;
  // The logged packets, copied out of the unit's streams block by block, into storage
  // sized once (growing it packet by packet costs more than the geometry).
  size_t words = 0;
  for (const distribution::LoggedPacket& p : log_.packets) words += p.words;
  out.words.reserve(out.words.size() + words);
  out.packets.reserve(out.packets.size() + log_.packets.size());
  out.blocks.reserve(out.blocks.size() + log_.block_ends.size() + 1);
  size_t next_end = 0;
  const uint32_t total = static_cast<uint32_t>(log_.packets.size());
  uint32_t begin = 0;
  while (begin < total) {
    while (next_end < log_.block_ends.size() && log_.block_ends[next_end] <= begin) ++next_end;
    const uint32_t end = next_end < log_.block_ends.size() ? log_.block_ends[next_end] : total;
    GeometryBlock block;
    block.rasterizer = log_.packets[begin].rasterizer;
    block.first_packet = static_cast<uint32_t>(out.packets.size());
    for (uint32_t i = begin; i < end; ++i) {
      distribution::LoggedPacket p = log_.packets[i];
      const uint32_t* src = distributor_.stream(p.rasterizer).data() + p.offset;
      p.offset = static_cast<uint32_t>(out.words.size());
      out.words.insert(out.words.end(), src, src + p.words);
      out.packets.push_back(p);
    }
    block.packets = end - begin;
    out.blocks.push_back(block);
    begin = end;
  }
  log_.clear();
}

}  // namespace pom::geometry
