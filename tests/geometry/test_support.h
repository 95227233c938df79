// Shared helpers of the geometry tests: building post-transform vertex buffers and
// raster states, decoding the command streams the distributor writes, following the
// NextR chain the way a fragment processor does, and brute-force coverage of a primitive
// packet (evaluating its edge functions at every pixel centre of its box).
#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "distribution/distributor.h"
#include "distribution/pomegranate_policy.h"
#include "geometry/geometry_stage.h"
#include "records/ring_records.h"
#include "records/vertex_layout.h"

namespace pom::test {

namespace rec = pom::records;

// A post-transform vertex buffer of one layout.
struct VertexBuffer {
  rec::VertexLayout layout;
  std::vector<float> words;

  explicit VertexBuffer(uint32_t varyings = 1, uint32_t clip = 0, uint32_t cull = 0,
                        uint32_t interpolation = rec::kInterpSmooth);
  uint32_t count() const { return static_cast<uint32_t>(words.size() / layout.stride()); }
  // Appends a vertex; varyings default to (x, y, z, w) of the position for easy checks.
  uint32_t add(float x, float y, float z, float w);
  float* vertex(uint32_t i) { return words.data() + size_t(i) * layout.stride(); }
  float* varying(uint32_t i, uint32_t slot) {
    return vertex(i) + layout.varyings_offset() + 4 * slot;
  }
  float* distances(uint32_t i) { return vertex(i) + rec::kVertexWordDistances; }
  // Adds a vertex at window position (wx, wy, wz) for a viewport of width x height,
  // clip w = w.
  uint32_t add_window(float wx, float wy, float wz, float w, uint32_t width, uint32_t height);

  geometry::DrawInput draw(geometry::Topology topology) const;
};

// A raster state whose viewport and scissor cover a width x height framebuffer.
geometry::RasterState full_state(uint32_t width, uint32_t height);

std::unique_ptr<distribution::Distributor> make_distributor(
    uint32_t rasterizers, const geometry::GeometryConfig& config = {});

// One decoded record.
struct Record {
  uint32_t type = 0;
  uint32_t offset = 0;  // word offset in its stream
  uint32_t size = 0;
  const uint32_t* words = nullptr;
};
std::vector<Record> decode_stream(const distribution::CommandStream& stream);

// A primitive packet as read from a stream.
struct Packet {
  uint32_t rasterizer = 0;
  uint32_t sequence = 0;
  uint32_t primitive_id = 0;
  uint32_t kind = 0;
  bool front = false;
  geometry::PixelRect box;
  const uint32_t* words = nullptr;
  uint32_t size = 0;
};
Packet packet_from(const Record& r, uint32_t rasterizer);

// What following the NextR chain from the pass's first rasterizer produced.
struct ChainWalk {
  bool ok = true;                           // false: a malformed or dead-ended chain
  std::vector<Packet> packets;              // in visit order
  std::vector<uint32_t> blocks_primitives;  // primitives per block
  uint32_t barriers = 0;
  uint32_t states_seen = 0;
  std::string error;
};
// Walks the chain the way a fragment processor listens: one stream at a time, switching
// on NextR, meeting each barrier in the current stream and consuming its copies in all
// others, ending at BarrierF(EndOfPass).
ChainWalk follow_chain(const distribution::Distributor& d);

// Pixels (x, y) inside the packet's edge functions within its box.
std::vector<std::pair<int32_t, int32_t>> packet_coverage(const Packet& p);
int64_t edge_value(const uint32_t* packet, uint32_t plane, int32_t x, int32_t y);

// Plane equation value a0 + dadx * x + dady * y at pixel (x, y), in double.
double plane_at(const float* plane3, int32_t x, int32_t y);
inline const float* packet_floats(const Packet& p) {
  return reinterpret_cast<const float*>(p.words);
}

// Runs one draw through a fresh stage and distributor pass; returns all packets in chain
// order.
struct DrawResult {
  std::unique_ptr<distribution::Distributor> distributor;  // owns the streams `walk` points into
  geometry::Status status;
  geometry::GeometryCounters counters;
  ChainWalk walk;
};
DrawResult run_one_draw(const geometry::DrawInput& draw, const geometry::RasterState& state,
                        uint32_t rasterizers = 4, const geometry::GeometryConfig& config = {});

}  // namespace pom::test
