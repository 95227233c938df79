// RingNetwork implementation (see ring_network.h).
#include "rings/ring_network.h"

#include <algorithm>
#include <cstring>
#include <sstream>

namespace pom::rings {

using namespace pom::records;

bool RingNetwork::create(const RingNetworkSpec& spec, RingNetwork* out, std::string* error) {
  if (spec.sources == 0 || spec.destinations == 0 || spec.fifo_entries == 0 || spec.entry_words == 0) {
    *error = "a ring network needs at least one source, destination, FIFO entry and entry word";
    return false;
  }
  const uint32_t capacity = std::max(1u, spec.fifo_entries / spec.sources);
  if (capacity > (1u << 30)) {
    *error = "ring capacity " + std::to_string(capacity) + " exceeds 2^30 entries";
    return false;
  }
  const uint64_t ring = (uint64_t(kRingWordEntries) + uint64_t(capacity) * spec.entry_words + kRingCanaryWords + 3) & ~3ull;
  const uint64_t total = ring * spec.sources * spec.destinations;
  if (total > UINT32_MAX) {
    std::ostringstream msg;
    msg << "rings of " << capacity << " entries x " << spec.entry_words << " words for " << spec.sources << "x"
        << spec.destinations << " pairs need " << total << " words, more than 32-bit offsets reach";
    *error = msg.str();
    return false;
  }
  out->spec_ = spec;
  out->capacity_ = capacity;
  out->ring_words_ = static_cast<uint32_t>(ring);
  return true;
}

void RingNetwork::initialize(uint32_t* words) const {
  for (uint32_t s = 0; s < spec_.sources; ++s) {
    for (uint32_t d = 0; d < spec_.destinations; ++d) {
      uint32_t* ring = words + ring_offset(s, d);
      // The header only: an entry is read only after it was written, and clearing every
      // entry cost a run up to ~1 ms (megabytes of fragment rings) before every draw.
      std::memset(ring, 0, sizeof(uint32_t) * kRingWordEntries);
      for (uint32_t i = 0; i < kRingCanaryWords; ++i) {
        ring[i] = kRingCanaryHead;
        ring[pom_ring_tail_canary(capacity_, spec_.entry_words) + i] = kRingCanaryTail;
      }
      ring[kRingWordCapacity] = capacity_;
      ring[kRingWordEntryWords] = spec_.entry_words;
    }
  }
}

std::vector<std::string> RingNetwork::check(const uint32_t* words) const {
  std::vector<std::string> problems;
  const uint32_t tail = pom_ring_tail_canary(capacity_, spec_.entry_words);
  for (uint32_t s = 0; s < spec_.sources; ++s) {
    for (uint32_t d = 0; d < spec_.destinations; ++d) {
      const uint32_t* ring = words + ring_offset(s, d);
      std::ostringstream msg;
      for (uint32_t i = 0; i < kRingCanaryWords; ++i) {
        if (ring[i] != kRingCanaryHead) msg << " head canary word " << i << " is 0x" << std::hex << ring[i] << std::dec;
        if (ring[tail + i] != kRingCanaryTail)
          msg << " tail canary word " << i << " is 0x" << std::hex << ring[tail + i] << std::dec;
      }
      if (ring[kRingWordCapacity] != capacity_) msg << " capacity overwritten (" << ring[kRingWordCapacity] << ")";
      if (ring[kRingWordEntryWords] != spec_.entry_words) msg << " entry size overwritten";
      if (ring[kRingWordWrite] >= 2 * capacity_ || ring[kRingWordRead] >= 2 * capacity_)
        msg << " positions out of range (write " << ring[kRingWordWrite] << ", read " << ring[kRingWordRead] << ")";
      if (!msg.str().empty()) {
        problems.push_back("ring " + std::to_string(s) + "->" + std::to_string(d) + ":" + msg.str());
      }
    }
  }
  return problems;
}

uint32_t RingNetwork::occupancy(const uint32_t* words, uint32_t source, uint32_t destination) const {
  const uint32_t* ring = words + ring_offset(source, destination);
  return pom_ring_occupancy(ring[kRingWordWrite], ring[kRingWordRead], capacity_);
}

bool RingNetwork::push(uint32_t* words, uint32_t source, uint32_t destination, const uint32_t* entry) const {
  return push_record(words, source, destination, entry, spec_.entry_words);
}

bool RingNetwork::push_record(uint32_t* words, uint32_t source, uint32_t destination, const uint32_t* record,
                              uint32_t record_words) const {
  if (record_words > spec_.entry_words) return false;
  uint32_t* ring = words + ring_offset(source, destination);
  const uint32_t write = ring[kRingWordWrite];
  if (pom_ring_occupancy(write, ring[kRingWordRead], capacity_) >= capacity_) return false;
  uint32_t* entry = ring + pom_ring_entry_offset(write, capacity_, spec_.entry_words);
  std::memcpy(entry, record, sizeof(uint32_t) * record_words);
  std::memset(entry + record_words, 0, sizeof(uint32_t) * (spec_.entry_words - record_words));
  ring[kRingWordWrite] = pom_ring_advance(write, capacity_);
  ring[kRingWordHighWater] =
      pom_ring_high_water(ring[kRingWordHighWater], ring[kRingWordWrite], ring[kRingWordRead], capacity_);
  return true;
}

bool RingNetwork::pop(uint32_t* words, uint32_t source, uint32_t destination, uint32_t* entry) const {
  uint32_t* ring = words + ring_offset(source, destination);
  const uint32_t read = ring[kRingWordRead];
  if (ring[kRingWordWrite] == read) return false;  // empty
  std::memcpy(entry, ring + pom_ring_entry_offset(read, capacity_, spec_.entry_words),
              sizeof(uint32_t) * spec_.entry_words);
  ring[kRingWordRead] = pom_ring_advance(read, capacity_);
  return true;
}

}  // namespace pom::rings
