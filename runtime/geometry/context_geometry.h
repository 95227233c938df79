// The geometry units of a parallel submit's contexts (paper 4.2): each context's CPU
// geometry work -- primitive assembly, clipping, culling, setup, 64x64 subdivision and
// distribution into blocks of at most 16 primitives / 4096 fragments with Pomegranate's
// policy -- runs on that context's own std::thread, with its own GeometryStage and
// distribution processor, while the application's queue thread goes on shading the next
// draws' vertices. Each draw's blocks are kept (the packets and the rasterizer each block
// was sent to, and what its packets were charged), so that the pass's one distributor can
// later be fed the contexts' blocks in the order the sequencer chooses at block
// granularity (Distributor::append_block).
//
// A draw's blocks end with the draw: each draw starts a new block on the rasterizer where
// the context's round robin is, so that a draw's block count is known per draw and the
// sequencer can place the draw's blocks as the work operation of that draw. Pixels do not
// depend on block boundaries (the NextR chain keeps API order across any of them).
//
// Determinism: a context's blocks depend only on its own draws, never on thread timing;
// the order they reach the rasterizers is the sequencer's, which is deterministic too.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "distribution/distributor.h"
#include "geometry/geometry_stage.h"

namespace pom::geometry {

// One block of a draw: packets [first_packet, first_packet + packets) of DrawGeometry.
struct GeometryBlock {
  uint32_t rasterizer = 0;
  uint32_t first_packet = 0;
  uint32_t packets = 0;
};

// What one draw's geometry produced.
struct DrawGeometry {
  std::vector<uint32_t> words;                        // the packets, back to back
  std::vector<distribution::LoggedPacket> packets;    // offsets index `words`
  std::vector<GeometryBlock> blocks;
  Status status;                            // the first failure, if any
  uint64_t input_primitives = 0;                      // assembled from the draw
};

// One draw call's geometry input: the shaded vertices (copied out of the vertex stage's
// buffer, which the next draw overwrites) for all instances, and the indices.
struct GeometryCall {
  std::vector<float> vertices;   // instance_count * input.vertex_count vertices
  std::vector<uint8_t> indices;  // input.index_count indices of input.index_type
  uint32_t instance_count = 0;
  DrawInput input;     // pointers are set by the unit
  RasterState raster;
};

class ContextGeometry {
 public:
  // `results` holds a slot per draw of the pass; this unit writes only the slots of the
  // draws given to it, and only until finish() returns.
  ContextGeometry(uint32_t rasterizers, const GeometryConfig& config, std::vector<DrawGeometry>* results);
  ~ContextGeometry();
  ContextGeometry(const ContextGeometry&) = delete;
  ContextGeometry& operator=(const ContextGeometry&) = delete;

  // An empty vertex buffer for the next call, with the capacity of one the unit is done
  // with when it has one: fresh large allocations are mapped and unmapped by the
  // allocator each time, and their page faults cost more than the geometry itself.
  std::vector<float> spare_vertices();

  // Queues a call of draw `slot` (the calls of one draw one after another, then end_draw).
  void add_call(uint32_t slot, GeometryCall call);
  // The draw's calls are all queued: its blocks are complete once the unit gets here.
  void end_draw(uint32_t slot);
  // Waits until everything queued is done and stops the thread.
  void finish();

  // Valid after finish().
  const GeometryCounters& counters() const { return stage_.counters(); }

 private:
  struct Job {
    uint32_t slot = 0;
    bool end = false;
    GeometryCall call;
  };
  void run();
  void process(Job& job);
  void close_draw(uint32_t slot);

  GeometryStage stage_;
  distribution::Distributor distributor_;
  distribution::PacketLog log_;
  std::vector<DrawGeometry>* results_;
  uint32_t open_slot_ = UINT32_MAX;  // the draw the distributor's pass belongs to

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> jobs_;
  std::vector<std::vector<float>> spare_;  // vertex buffers of processed calls
  bool closing_ = false;
  std::thread thread_;
};

}  // namespace pom::geometry
