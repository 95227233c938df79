// Distribution processor (see distributor.h).
#include "distribution/distributor.h"

#include <algorithm>
#include <cstring>

#include "distribution/pomegranate_policy.h"
#include "records/ring_records.h"

namespace pom::distribution {

namespace rec = pom::records;

Distributor::Distributor(uint32_t rasterizer_count, std::unique_ptr<DistributionPolicy> policy)
    : count_(rasterizer_count == 0
                 ? 1
                 : (rasterizer_count > kMaxRasterizers ? kMaxRasterizers : rasterizer_count)),
      policy_(policy ? std::move(policy) : std::make_unique<PomegranatePolicy>()),
      streams_(count_),
      counters_(count_),
      mesh_(count_) {
  tile_ = policy_->tile_size();
  split_tiles_ = tile_ != 0 && count_ > 1;
  policy_->begin_pass(count_);
  first_rasterizer_ = chain_ = policy_->current();
}

void Distributor::begin_pass() {
  for (auto& s : streams_) s.clear();
  for (auto& c : counters_) c = RasterizerCounters{};
  for (auto& m : mesh_) m = MeshState{};
  sequence_ = 0;
  barriers_r_ = barriers_f_ = 0;
  replayed_blocks_ = 0;
  pending_split_ = false;
  policy_->begin_pass(count_);
  first_rasterizer_ = chain_ = policy_->current();
}

void Distributor::end_pass() {
  if (pending_split_) apply_tile_split();
  policy_->end_pass(*this);
  barrier(rec::kRecordBarrierF, rec::kBarrierActionEndOfPass);
}

void Distributor::apply_tile_split() {
  pending_split_ = false;
  CommandStream& s = streams_[split_stream_];
  const size_t offset = split_offset_;
  const uint32_t words = split_words_;
  const uint32_t box_min = s.data()[offset + rec::kPrimWordBoxMin];
  const uint32_t box_max = s.data()[offset + rec::kPrimWordBoxMax];
  // Boxes are inside the framebuffer (non-negative 16-bit coordinates).
  const uint32_t x0 = rec::pom_unpack_x(box_min), y0 = rec::pom_unpack_y(box_min);
  const uint32_t x1 = rec::pom_unpack_x(box_max), y1 = rec::pom_unpack_y(box_max);
  if (x1 < x0 || y1 < y0) return;  // an empty box: nothing to cut
  RasterizerCounters& c = counters_[split_stream_];
  bool first = true;
  uint32_t first_min = box_min, first_max = box_max;
  for (uint32_t ty = y0 / tile_; ty <= y1 / tile_; ++ty) {
    for (uint32_t tx = x0 / tile_; tx <= x1 / tile_; ++tx) {
      if (tile_owner(tx, ty, count_) != split_stream_) continue;
      const uint32_t piece_min = rec::pom_pack_xy(std::max(x0, tx * tile_), std::max(y0, ty * tile_));
      const uint32_t piece_max =
          rec::pom_pack_xy(std::min(x1, tx * tile_ + tile_ - 1), std::min(y1, ty * tile_ + tile_ - 1));
      if (first) {
        // The packet itself keeps the first tile; it is rewritten after the copies, which
        // are made from it.
        first = false;
        first_min = piece_min;
        first_max = piece_max;
        continue;
      }
      uint32_t* copy = s.append(words);
      std::memcpy(copy, s.data() + offset, words * sizeof(uint32_t));
      copy[rec::kPrimWordSequence] = sequence_++;
      copy[rec::kPrimWordBoxMin] = piece_min;
      copy[rec::kPrimWordBoxMax] = piece_max;
      ++c.tile_copies;
      c.ring_words += words;
    }
  }
  uint32_t* packet = s.data_mutable() + offset;
  packet[rec::kPrimWordBoxMin] = first_min;
  packet[rec::kPrimWordBoxMax] = first_max;
}

void Distributor::chain_to(uint32_t r) {
  ++counters_[chain_].chain_next_r;
  end_block(chain_, r);
}

void Distributor::charge_pre_transform(uint64_t mask, uint32_t vertices) {
  while (mask) {
    const uint32_t r = static_cast<uint32_t>(__builtin_ctzll(mask));
    mask &= mask - 1;
    if (r >= count_) break;
    counters_[r].pre_transform_vertices += vertices;
    counters_[r].pre_transform_flits += uint64_t(vertices) * rec::kVertexPacketFlits;
  }
}

void Distributor::append_block(uint32_t r, const uint32_t* words, const LoggedPacket* packets, size_t count) {
  if (r >= count_) r = count_ - 1;  // a block made for more rasterizers (not the layer's use)
  if (replayed_blocks_ == 0 && sequence_ == 0 && barriers_r_ + barriers_f_ == 0) {
    // Nothing of the pass is written yet: it starts where the block is.
    first_rasterizer_ = chain_ = r;
  } else {
    end_block(chain_, r);
  }
  ++replayed_blocks_;
  RasterizerCounters& c = counters_[r];
  for (size_t i = 0; i < count; ++i) {
    const LoggedPacket& p = packets[i];
    uint32_t* dst = streams_[r].append(p.words);
    std::memcpy(dst, words + p.offset, p.words * sizeof(uint32_t));
    dst[rec::kPrimWordSequence] = sequence_++;
    ++c.primitives;
    c.estimated_fragments += p.estimated_fragments;
    c.vertex_packets += p.vertex_packets;
    c.vertex_flits += uint64_t(p.vertex_packets) * rec::kVertexPacketFlits;
    c.ring_words += p.words;
  }
}

void Distributor::end_block(uint32_t from, uint32_t next) {
  if (log_) log_->block_ends.push_back(static_cast<uint32_t>(log_->packets.size()));
  uint32_t* p = streams_[from].append(rec::kNextRWords);
  p[0] = rec::pom_make_header(rec::kRecordNextR, rec::kNextRWords, 0);
  p[1] = next;
  RasterizerCounters& c = counters_[from];
  chain_ = next;
  ++c.next_r;
  c.next_r_flits += rec::kNextRFlits;
  c.ring_words += rec::kNextRWords;
  mesh_[from] = MeshState{};
}

bool Distributor::broadcast_state(uint32_t kind, const uint32_t* payload, uint32_t payload_words,
                                  uint32_t bracket) {
  if (payload_words > rec::kStateMaxPayloadWords || (payload_words && !payload)) return false;
  if (pending_split_) apply_tile_split();
  if (bracket != 0 && bracket != rec::kRecordBarrierR && bracket != rec::kRecordBarrierF)
    return false;
  if (bracket) barrier(bracket, rec::kBarrierActionNone);
  const uint32_t words = rec::kStateFixedWords + payload_words;
  for (uint32_t r = 0; r < count_; ++r) {
    uint32_t* p = streams_[r].append(words);
    p[0] = rec::pom_make_header(rec::kRecordState, words, 0);
    p[1] = kind;
    if (payload_words) std::memcpy(p + 2, payload, payload_words * sizeof(uint32_t));
    RasterizerCounters& c = counters_[r];
    ++c.state_commands;
    c.state_flits += rec::pom_state_command_flits(payload_words);
    c.ring_words += words;
  }
  if (bracket) barrier(bracket, rec::kBarrierActionNone);
  return true;
}

void Distributor::barrier(uint32_t record_type, uint32_t action, uint32_t arg0, uint32_t arg1) {
  if (pending_split_) apply_tile_split();
  const uint32_t sequence = barrier_sequence_++;
  const uint32_t resume = chain_;
  ++(record_type == rec::kRecordBarrierR ? barriers_r_ : barriers_f_);
  for (uint32_t r = 0; r < count_; ++r) {
    uint32_t* p = streams_[r].append(rec::kBarrierWords);
    p[0] = rec::pom_make_header(record_type, rec::kBarrierWords, 0);
    p[1] = sequence;
    p[2] = resume;
    p[3] = action;
    p[4] = arg0;
    p[5] = arg1;
    RasterizerCounters& c = counters_[r];
    ++c.barriers;
    c.barrier_flits += rec::kBarrierFlits;
    c.ring_words += rec::kBarrierWords;
    mesh_[r] = MeshState{};
  }
}

}  // namespace pom::distribution
