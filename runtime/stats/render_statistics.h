// Statistics of the Pomegranate machine (DESIGN.md section 8, paper section 5): one record
// per render pass with the work every unit did, which path rendered it (the layer, or the
// driver after a fallback, with the reason), and the load balance of each unit type as
// the paper's Tables 3 and 4 give it (the busiest and the idlest unit over the average).
// Plain C++; the layer fills the records and writes them as JSON (schema in
// docs/statistics.md) to POMEGRANATE_STATS when the device is destroyed.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pom::stats {

// Per-unit work, one entry per pipeline i of the n.
struct RasterizerWork {
  uint64_t primitives = 0, quads = 0, fragments = 0, stalls = 0;
};
struct TextureWork {
  uint64_t quads = 0, fragments = 0, killed_quads = 0, stalls = 0;
  uint64_t texel_requests = 0;  // texel-block requests to pipeline i's texture memory (owner i)
};
struct FragmentWork {
  uint64_t quads = 0, fragments = 0, passed = 0, stalls = 0;
};

struct GeometryWork {
  uint64_t draws = 0, vertices = 0, input_primitives = 0, clipped = 0, culled = 0, setup_primitives = 0,
           subdivided = 0, pieces = 0;
};

// Network traffic of a pass in the paper's flits (traffic_model.h), by type, and what the
// architecture's ordering cost.
struct TrafficWork {
  uint64_t geometry_flits = 0, sequencer_flits = 0, texture_flits = 0, fragment_flits = 0, display_flits = 0;
  uint64_t geometry_ring_words = 0;  // the words our own ring records took (not the paper's)
  uint64_t total_flits() const {
    return geometry_flits + sequencer_flits + texture_flits + fragment_flits + display_flits;
  }
};

// How full a network's rings got over the pass (the fullest of its machine runs).
struct RingFillWork {
  uint64_t rings = 0, capacity = 0, high_water = 0;
  double mean_high_water = 0;
};

// The merged pass of a parallel submit (VK_POMEGRANATE_parallel_api, docs/parallel-api.md):
// the work of each graphics context, and the sequencer's traffic for it (paper 4.2).
struct ContextWork {
  uint64_t draws = 0;      // draw commands of the context in the pass
  uint64_t triangles = 0;  // primitives the geometry stage assembled from them
};
struct ParallelWork {
  uint32_t contexts = 0;  // 0: not a parallel submit's pass
  std::vector<ContextWork> per_context;
  // Sequencer commands, each one 1-flit packet (paper 4.2): Start from the distribution
  // processors, Yield broadcast by them, Execute(ctx) broadcast to the rasterizers.
  uint64_t starts = 0, yields = 0, executes = 0;
  uint64_t advances = 0, awaits = 0;  // sequence points of the resolved program
  uint64_t sequencer_flits() const { return starts + yields + executes; }
  // The blocks as the rasterizers executed them, in order: blocks [first_block,
  // first_block + blocks) of context ctx's draw-th draw (block granularity; empty when the
  // pass ran at draw granularity).
  struct ExecutedRun {
    uint32_t ctx = 0, draw = 0, first_block = 0, blocks = 0;
  };
  std::vector<ExecutedRun> order;
  bool block_granular = false;  // Start/Yield/Execute count blocks, not draws
};

// Where the layer's time went in a pass it rendered (issue 15 item 6): host wall time per
// phase (nanoseconds), the process's CPU time over the pass (lavapipe's worker threads
// included), and the device time per machine kernel (timestamps between dispatches on
// lavapipe's queue thread). Phases: planning (at submit, first-use translations
// included), load (the driver's begin/end and the copies into fragment memory), vertex
// shading, the CPU geometry stage and distribution (not measured in a block-granular
// parallel pass, where it runs on the contexts' threads), the fragment machine's runs
// (machine_submit: of that, recording, submitting and waiting for rounds), display
// (fragment memory back and query results).
struct TimeWork {
  uint64_t planning_ns = 0, load_ns = 0, vertex_ns = 0, geometry_ns = 0, machine_ns = 0, machine_submit_ns = 0,
           display_ns = 0;
  uint64_t wall_ns = 0, cpu_ns = 0;           // the whole pass, planning excluded
  std::map<std::string, uint64_t> kernel_ns;  // by kernel name (machine/fragment_machine.h Kernel)
};

struct RenderPassRecord {
  uint32_t index = 0;  // in the device's order of execution
  uint32_t frame = 0;
  uint32_t width = 0, height = 0;
  bool rendered_by_layer = false;
  std::string fallback_reason;  // set when the driver rendered it
  GeometryWork geometry;
  std::vector<RasterizerWork> rasterizers;
  std::vector<TextureWork> textures;
  std::vector<FragmentWork> fragments;
  uint64_t next_r = 0, barriers = 0, state_copies = 0;
  uint64_t barrier_r = 0, barrier_f = 0;  // barrier commands by type (`barriers`: as the machine saw them)
  uint64_t chain_next_r = 0;              // of the NextR: chaining the copies of multi-destination pieces
  uint64_t tile_copies = 0;               // extra packets of the tile split (screen-partitioned architectures)
  uint64_t rounds = 0, submits = 0;
  RingFillWork primitive_rings, texture_rings, fragment_rings;
  TrafficWork traffic;
  ParallelWork parallel;
  TimeWork time;
};

// min/max over average of one per-unit quantity (1.0 = perfect balance); 0 when the
// average is 0.
struct Balance {
  double min_over_average = 0, max_over_average = 0;
  uint64_t total = 0;
};
Balance balance_of(const std::vector<uint64_t>& per_unit);

class RenderStatistics {
 public:
  explicit RenderStatistics(uint32_t pipelines = 1) : pipelines_(pipelines) {}

  // A new record for a pass about to run (sized for n units), returned for filling.
  RenderPassRecord& begin_pass(uint32_t width, uint32_t height);
  // A pass the driver rendered.
  void record_fallback(uint32_t width, uint32_t height, const std::string& reason);
  // A present: later passes belong to the next frame.
  void next_frame() { ++frame_; }
  // The architecture named in the document (POMEGRANATE_ARCH); "pomegranate" by default.
  void set_architecture(const std::string& name) { architecture_ = name; }
  const std::string& architecture() const { return architecture_; }

  const std::vector<RenderPassRecord>& passes() const { return passes_; }
  uint32_t pipelines() const { return pipelines_; }

  // The whole document (schema "pomegranate-stats/1").
  std::string to_json() const;
  // Writes to_json() to `path` (through a temporary file and a rename, so a reader never
  // sees half a file); false with the reason in *error.
  bool write(const std::string& path, std::string* error) const;

 private:
  uint32_t pipelines_;
  uint32_t frame_ = 0;
  std::string architecture_ = "pomegranate";
  std::vector<RenderPassRecord> passes_;
};

}  // namespace pom::stats
