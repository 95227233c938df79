// Network traffic of one render pass in the paper's units (sections 3.1-3.6 and 5.3): the
// packet sizes of every traffic type, in one place, and the arithmetic that turns the
// distributor's and the machine's counts into bytes by type (geometry, sequencer,
// texture, fragment, display). Bytes are flits x 20: a 160-bit flit is the network's
// quantum (3.1), and a packet is a whole number of flits with a 24-bit header.
//
// Every packet between two units is counted, including the 1/n share whose source and
// destination are in the same pipeline, as the paper's per-port figures are; a stage
// boundary that an architecture keeps inside a pipeline (distribution/architecture.h
// NetworkModel) is not counted at all. What each type holds, and what is not modelled, is
// documented in docs/statistics.md.
#pragma once

#include <cstdint>

#include "records/ring_records.h"

namespace pom::stats {

// ---- Packet sizes (paper) ----------------------------------------------------------------
constexpr uint32_t kFlitBytes = records::kFlitBits / 8;  // 20
// 3.2: vertex packets 2 flits, NextR 1 flit (records/ring_records.h); state commands by
// payload (pom_state_command_flits), barriers 1 flit.
// 3.4: a quad packet (4 colours, 4 sample masks, depth and its slopes, position: 241 bits).
constexpr uint32_t kQuadPacketFlits = 2;
// 3.4: a texture cache miss is a 160-bit request and a 640-bit reply (16 texels).
constexpr uint32_t kTextureRequestFlits = 1;
constexpr uint32_t kTextureReplyFlits = 4;
// 4.1: a NextR / barrier a rasterizer could not piggyback goes alone: one flit.
constexpr uint32_t kOrderingPacketFlits = 1;
// 4.2: Start, Yield and the sequencer's execute commands carry a context number and a
// few bits: one flit each.
constexpr uint32_t kSequencerPacketFlits = 1;
// 3.6: a display request is one flit; the reply carries a quad's pixels (all of the
// fragment processor's words of the quad slot) behind the header.
constexpr uint32_t kDisplayRequestFlits = 1;
constexpr uint32_t display_reply_flits(uint32_t slot_words) {
  return (records::kPacketHeaderBits + 32u * slot_words + records::kFlitBits - 1u) / records::kFlitBits;
}

struct TrafficFlits {
  uint64_t geometry = 0, sequencer = 0, texture = 0, fragment = 0, display = 0;
  uint64_t total() const { return geometry + sequencer + texture + fragment + display; }
};

// 4.2: with one context, the distribution processor sends Start to the sequencer, and
// yields once it has sent one NextR to every rasterizer (and at the end of its work):
// each yield is a Yield broadcast to the n rasterizers, the sequencer's execute command
// to each of them, and the next Start.
inline uint64_t sequencer_flits(uint64_t next_r, uint32_t n) {
  const uint64_t yields = next_r / (n ? n : 1) + 1;
  return yields * (uint64_t(1) + 2ull * n) * kSequencerPacketFlits;
}

// Display of a width x height framebuffer whose quad slots hold `slot_words` words:
// every quad read once at the end of the pass (a request and a reply).
inline uint64_t display_flits(uint32_t width, uint32_t height, uint32_t slot_words) {
  const uint64_t quads = uint64_t((width + 1) / 2) * ((height + 1) / 2);
  return quads * (kDisplayRequestFlits + display_reply_flits(slot_words));
}

}  // namespace pom::stats
