// Distribution processor (see distributor.h).
#include "distribution/distributor.h"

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
  policy_->begin_pass(count_);
  first_rasterizer_ = policy_->current();
}

void Distributor::begin_pass() {
  for (auto& s : streams_) s.clear();
  for (auto& c : counters_) c = RasterizerCounters{};
  for (auto& m : mesh_) m = MeshState{};
  sequence_ = 0;
  policy_->begin_pass(count_);
  first_rasterizer_ = policy_->current();
}

void Distributor::end_pass() { barrier(rec::kRecordBarrierF, rec::kBarrierActionEndOfPass); }

void Distributor::end_block(uint32_t from, uint32_t next) {
  uint32_t* p = streams_[from].append(rec::kNextRWords);
  p[0] = rec::pom_make_header(rec::kRecordNextR, rec::kNextRWords, 0);
  p[1] = next;
  RasterizerCounters& c = counters_[from];
  ++c.next_r;
  c.next_r_flits += rec::kNextRFlits;
  c.ring_words += rec::kNextRWords;
  mesh_[from] = MeshState{};
}

bool Distributor::broadcast_state(uint32_t kind, const uint32_t* payload, uint32_t payload_words,
                                  uint32_t bracket) {
  if (payload_words > rec::kStateMaxPayloadWords || (payload_words && !payload)) return false;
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
  const uint32_t sequence = barrier_sequence_++;
  const uint32_t resume = policy_->current();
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
