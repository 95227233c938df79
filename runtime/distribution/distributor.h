// The distribution processor of one graphics context (paper sections 3.2 and 4.1): it
// owns one command stream per rasterizer, asks its policy where every primitive piece
// goes, writes NextR at every block end so that the blocks form a linked list in API
// order, broadcasts state commands to all rasterizers, emits BarrierR / BarrierF, and
// counts work and traffic per rasterizer.
//
// A pass is begin_pass() ... end_pass(); end_pass() emits BarrierF(EndOfPass). Readers
// start the pass in the stream of first_rasterizer().
//
// The ordering chain: the distributor tracks the stream the NextR chain is in (the
// policy's end_block() moves it). A primitive emitted to another stream (a piece a policy
// sends to several rasterizers) first gets NextR(that stream) in the chain's stream, so
// the chain visits every copy, in emission order, and barriers resume where the chain is.
//
// The tile split: with a policy whose tile_size() is not 0, each emitted copy is cut to
// the tiles its rasterizer owns once the caller has filled it (at the distributor's next
// call): its box becomes the first such tile's part of the box and a copy (same setup,
// new sequence number) is appended for every further tile. Tile edges are even, so no
// 2x2 quad is split; the rasterizer only scans inside the box, so each pixel is
// rasterized by one rasterizer exactly and the pixels do not change.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "distribution/command_stream.h"
#include "distribution/distribution_policy.h"
#include "records/ring_records.h"

namespace pom::distribution {

// What the distributor counts per rasterizer, for the statistics: work (primitives,
// estimated fragments, blocks) and network traffic by record type in the paper's units
// (160-bit flits: vertex packet 2 flits, NextR 1 flit, ...) next to the words our own ring
// records take.
struct RasterizerCounters {
  uint64_t primitives = 0;           // primitive packets (pieces of subdivided ones count each)
  uint64_t estimated_fragments = 0;  // sum of the pieces' estimates
  uint64_t vertex_packets = 0;       // paper vertex packets (mesh reuse inside a block)
  uint64_t next_r = 0;               // NextR commands received (blocks ended here)
  uint64_t state_commands = 0;
  uint64_t barriers = 0;
  uint64_t chain_next_r = 0;  // of next_r: inserted to chain the copies of a multi-destination piece
  uint64_t tile_copies = 0;   // extra packets of the tile split (not in `primitives`, no traffic)
  uint64_t pre_transform_vertices = 0;  // sort-first: untransformed vertices received

  uint64_t vertex_flits = 0;
  uint64_t next_r_flits = 0;
  uint64_t state_flits = 0;
  uint64_t barrier_flits = 0;
  uint64_t pre_transform_flits = 0;  // sort-first's pre-T&L vertex traffic (not in total_flits())
  uint64_t ring_words = 0;  // words of our ring records

  uint64_t total_flits() const { return vertex_flits + next_r_flits + state_flits + barrier_flits; }
};

// One primitive packet as a distributor emitted it, for replaying the block it belongs to
// into another distributor (Distributor::set_packet_log, append_block): the stream, where
// the packet starts in it (or, once copied out, in the copy), its size and what it was
// charged.
struct LoggedPacket {
  uint32_t rasterizer = 0;
  uint32_t offset = 0;  // words
  uint32_t words = 0;
  uint32_t estimated_fragments = 0;
  uint32_t vertex_packets = 0;
};

// Every packet emitted while the log is set, and after which packet each block ended
// (the index of the first packet of the next block, at every NextR).
struct PacketLog {
  std::vector<LoggedPacket> packets;
  std::vector<uint32_t> block_ends;
  void clear() {
    packets.clear();
    block_ends.clear();
  }
};

class Distributor final : public RouteSink {
 public:
  // Vertex ids are post-transform indices or clipper ids, never this value.
  static constexpr uint32_t kNoVertex = 0xffffffffu;

  // `rasterizer_count` is clamped to 1..64 (POMEGRANATE_PIPELINES is validated to that
  // range by the settings); a null policy means Pomegranate's with the default limits.
  Distributor(uint32_t rasterizer_count, std::unique_ptr<DistributionPolicy> policy);

  uint32_t rasterizer_count() const { return count_; }
  DistributionPolicy& policy() { return *policy_; }

  // Starts a pass: clears the streams (keeping their memory) and the counters.
  void begin_pass();
  // Ends the pass with BarrierF(EndOfPass) in every stream.
  void end_pass();
  uint32_t first_rasterizer() const { return first_rasterizer_; }

  // Hot path. Routes one primitive piece (may emit NextR first) and returns the
  // destination mask.
  uint64_t route(const PrimitiveSummary& prim) {
    if (__builtin_expect(pending_split_, 0)) apply_tile_split();
    return policy_->route(prim, *this);
  }
  // Appends a primitive packet of `words` words to rasterizer `r`, writes its sequence
  // number, accounts for it and returns the packet for the caller to fill (header, id,
  // box and setup). `id0..id2` are the primitive's vertices (kNoVertex where a line or
  // point has fewer), for the paper's vertex-packet count with mesh reuse in a block.
  __attribute__((always_inline)) uint32_t* emit_primitive(uint32_t r, uint32_t words,
                                                          uint32_t estimated_fragments,
                                                          uint32_t id0, uint32_t id1,
                                                          uint32_t id2) {
    if (__builtin_expect(pending_split_, 0)) apply_tile_split();
    if (__builtin_expect(r != chain_, 0)) chain_to(r);
    RasterizerCounters& c = counters_[r];
    MeshState& mesh = mesh_[r];
    // A vertex sent with the previous primitive of this block is not sent again; every
    // primitive sends at least one vertex packet (it carries the primitive's box).
    const uint32_t fresh = is_fresh(mesh, id0) + (id1 != kNoVertex && is_fresh(mesh, id1)) +
                           (id2 != kNoVertex && is_fresh(mesh, id2));
    const uint32_t packets = fresh ? fresh : 1;
    mesh.ids[0] = id0;
    mesh.ids[1] = id1;
    mesh.ids[2] = id2;
    if (__builtin_expect(log_ != nullptr, 0))
      log_->packets.push_back({r, static_cast<uint32_t>(streams_[r].size()), words, estimated_fragments, packets});
    ++c.primitives;
    c.estimated_fragments += estimated_fragments;
    c.vertex_packets += packets;
    c.vertex_flits += uint64_t(packets) * records::kVertexPacketFlits;
    c.ring_words += words;
    if (split_tiles_) {
      pending_split_ = true;
      split_stream_ = r;
      split_offset_ = streams_[r].size();
      split_words_ = words;
    }
    uint32_t* p = streams_[r].append(words);
    p[records::kPrimWordSequence] = sequence_++;
    return p;
  }

  // Broadcasts a state command (records::kState*) with up to kStateMaxPayloadWords words.
  // State is a value (last writer wins), so a plain broadcast keeps API order without a
  // barrier. `bracket` = records::kRecordBarrierR or kRecordBarrierF puts that barrier
  // before and after the command (the paper's glTexImage2D pattern) for state that must
  // not overlap the work around it; 0 for none. Returns false (and emits nothing) when
  // the payload is too long or `bracket` is not a barrier type.
  bool broadcast_state(uint32_t kind, const uint32_t* payload, uint32_t payload_words,
                       uint32_t bracket = 0);
  // Emits BarrierR or BarrierF (records::kRecordBarrier*) with an action to every stream.
  void barrier(uint32_t record_type, uint32_t action, uint32_t arg0 = 0, uint32_t arg1 = 0);

  // Logs every packet and block end into `log` (nullptr: stop). For a context's own
  // geometry unit, whose blocks the sequencer interleaves with other contexts' blocks
  // (geometry/context_geometry.h). Only for policies without tile split.
  void set_packet_log(PacketLog* log) { log_ = log; }

  // Replays one block another distributor produced (paper 4.2: the blocks of several
  // contexts' geometry units, in the order the sequencer chose): a NextR(r) ends the
  // pass's previous block wherever the chain is (the pass starts in r when this is its
  // first block), then the packets go to stream r with this pass's sequence numbers and
  // are charged as they were charged there. `packets[i].offset` indexes `words`.
  void append_block(uint32_t r, const uint32_t* words, const LoggedPacket* packets, size_t count);

  // RouteSink: NextR(next) into `from`'s stream; the chain is in `next`'s from now on.
  void end_block(uint32_t from, uint32_t next) override;
  // RouteSink: counts sort-first's pre-transform vertices for every rasterizer in `mask`.
  void charge_pre_transform(uint64_t mask, uint32_t vertices) override;

  const CommandStream& stream(uint32_t r) const { return streams_[r]; }
  const RasterizerCounters& counters(uint32_t r) const { return counters_[r]; }
  uint32_t packets_in_pass() const { return sequence_; }
  // Barriers of this pass by type (each is one command, copied into every stream).
  uint32_t barriers_r() const { return barriers_r_; }
  uint32_t barriers_f() const { return barriers_f_; }

 private:
  struct MeshState {
    uint32_t ids[3] = {kNoVertex, kNoVertex, kNoVertex};
  };
  static uint32_t is_fresh(const MeshState& m, uint32_t id) {
    return (id != m.ids[0]) & (id != m.ids[1]) & (id != m.ids[2]);
  }

  // Cuts the last emitted packet to its rasterizer's tiles (see the header comment).
  void apply_tile_split();
  // NextR(r) from the chain's stream, for a copy going elsewhere.
  void chain_to(uint32_t r);

  uint32_t count_;
  std::unique_ptr<DistributionPolicy> policy_;
  uint32_t tile_ = 0;          // policy's tile_size()
  bool split_tiles_ = false;   // tile_ != 0 and n > 1 (with one rasterizer it owns every tile)
  bool pending_split_ = false;
  uint32_t split_stream_ = 0, split_words_ = 0;
  size_t split_offset_ = 0;
  uint32_t chain_ = 0;  // the stream the NextR chain is in
  std::vector<CommandStream> streams_;
  std::vector<RasterizerCounters> counters_;
  std::vector<MeshState> mesh_;  // last primitive's vertices per rasterizer, this block
  uint32_t sequence_ = 0;
  uint32_t barrier_sequence_ = 0;
  uint32_t first_rasterizer_ = 0;
  uint32_t barriers_r_ = 0, barriers_f_ = 0;
  PacketLog* log_ = nullptr;
  uint32_t replayed_blocks_ = 0;  // append_block() calls this pass
};

}  // namespace pom::distribution
