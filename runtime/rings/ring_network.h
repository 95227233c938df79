// The rings between two stages of the Pomegranate network: one bounded FIFO per
// (source, destination) pair, as the paper's per-pair buffering requires for
// deadlock-free ordering (section 4.1). Each destination's FIFO of the paper's Table 2
// size is divided evenly among its sources ("the n pipeline architecture uses the same
// FIFOs as the 1 pipeline architecture, but divides them into n pieces"), at least one
// entry each. This class lays the rings out in one buffer of 32-bit words, initialises
// them, checks their canaries, and gives the CPU's producer and consumer operations
// (the geometry stage writes primitive rings from the CPU).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "records/ring_layout.h"

namespace pom::rings {

struct RingNetworkSpec {
  uint32_t sources = 1;
  uint32_t destinations = 1;
  uint32_t fifo_entries = 1;  // per destination, before division among the sources
  uint32_t entry_words = 1;
};

class RingNetwork {
 public:
  // Fails (returns false, reason in *error) for zero counts or a layout that does not fit
  // in 32-bit word offsets.
  static bool create(const RingNetworkSpec& spec, RingNetwork* out, std::string* error);

  const RingNetworkSpec& spec() const { return spec_; }
  uint32_t capacity() const { return capacity_; }  // entries per ring
  uint32_t ring_words() const { return ring_words_; }
  uint32_t total_words() const { return ring_words_ * spec_.sources * spec_.destinations; }
  uint32_t ring_offset(uint32_t source, uint32_t destination) const {
    return (source * spec_.destinations + destination) * ring_words_;
  }

  // Writes canaries, zero counters, capacity and entry size for every ring (the entries
  // keep whatever they held).
  void initialize(uint32_t* words) const;
  // One line per ring whose canaries or fixed fields are damaged; empty when all are intact.
  std::vector<std::string> check(const uint32_t* words) const;

  // CPU ring operations on the ring (source, destination) in `words`.
  uint32_t occupancy(const uint32_t* words, uint32_t source, uint32_t destination) const;
  bool push(uint32_t* words, uint32_t source, uint32_t destination, const uint32_t* entry) const;
  // Pushes a record of `record_words` <= entry words, zero-padded to a whole entry; false
  // when the ring is full or the record does not fit an entry.
  bool push_record(uint32_t* words, uint32_t source, uint32_t destination, const uint32_t* record,
                   uint32_t record_words) const;
  bool pop(uint32_t* words, uint32_t source, uint32_t destination, uint32_t* entry) const;

 private:
  RingNetworkSpec spec_;
  uint32_t capacity_ = 0;
  uint32_t ring_words_ = 0;
};

}  // namespace pom::rings
