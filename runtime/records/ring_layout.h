// The memory layout of a ring buffer (a bounded FIFO of the paper's network) in a device
// buffer of 32-bit words, shared by the CPU (which writes primitive rings from the
// geometry stage and checks canaries) and the stage kernels (compute_shaders/ring_access.glsl).
// Valid both as C++17 and as GLSL 4.50.
//
// One ring at word offset `base`:
//   base + 0 .. 3   head canary        kRingCanaryHead x 4
//   base + 4        write position     producer-owned, in [0, 2 * capacity)
//   base + 5        read position      consumer-owned, in [0, 2 * capacity)
//   base + 6        capacity           entries
//   base + 7        entry words        words per entry
//   base + 8        high-water mark    producer-owned: the most entries the ring has held
//   base + 9 .. 11  reserved (0)
//   base + 12 ..    entries            capacity * entry words
//   then            tail canary        kRingCanaryTail x 4
// The ring's size is rounded up to 4 words so every ring starts 16-byte aligned.
// Positions run over twice the capacity, so that a full ring (write = read + capacity)
// and an empty one (write = read) differ for any capacity, not only powers of two; a
// position's slot is the position modulo the capacity. A producer finding the ring full
// stops and resumes in the next round.
#ifndef POM_RING_LAYOUT_H
#define POM_RING_LAYOUT_H

#include "dual_language.h"

#ifdef __cplusplus
namespace pom::records {
#endif

POM_CONST uint kRingCanaryHead = 0x504f4d52u;  // "POMR"
POM_CONST uint kRingCanaryTail = 0x52494e47u;  // "RING"
POM_CONST uint kRingCanaryWords = 4u;
POM_CONST uint kRingWordWrite = 4u;
POM_CONST uint kRingWordRead = 5u;
POM_CONST uint kRingWordCapacity = 6u;
POM_CONST uint kRingWordEntryWords = 7u;
POM_CONST uint kRingWordHighWater = 8u;
POM_CONST uint kRingWordEntries = 12u;

POM_FN uint pom_ring_words(uint capacity, uint entry_words) {
  return (kRingWordEntries + capacity * entry_words + kRingCanaryWords + 3u) & ~3u;
}
POM_FN uint pom_ring_tail_canary(uint capacity, uint entry_words) {
  return kRingWordEntries + capacity * entry_words;
}

POM_FN uint pom_ring_occupancy(uint write, uint read, uint capacity) {
  // Positions are below 2 * capacity, so one conditional subtraction is the modulo (a
  // kernel's division is a scalar loop over the lanes).
  uint d = write + 2u * capacity - read;
  return d >= 2u * capacity ? d - 2u * capacity : d;
}
POM_FN uint pom_ring_slot(uint position, uint capacity) {
  return position < capacity ? position : position - capacity;
}
POM_FN uint pom_ring_advance(uint position, uint capacity) {
  return position + 1u == 2u * capacity ? 0u : position + 1u;
}
// Word offset from the ring's base of the entry at `position`.
POM_FN uint pom_ring_entry_offset(uint position, uint capacity, uint entry_words) {
  return kRingWordEntries + pom_ring_slot(position, capacity) * entry_words;
}
// `position` moved on by k <= capacity entries (a kernel's lanes taking entries at once).
POM_FN uint pom_ring_advance_by(uint position, uint k, uint capacity) {
  return position + k >= 2u * capacity ? position + k - 2u * capacity : position + k;
}
// The high-water mark after a producer's write: what the statistics report per network.
POM_FN uint pom_ring_high_water(uint high_water, uint write, uint read, uint capacity) {
  uint used = pom_ring_occupancy(write, read, capacity);
  return used > high_water ? used : high_water;
}

#ifdef __cplusplus
static_assert(pom_ring_words(1, 1) == 20, "");
static_assert(pom_ring_occupancy(0, 0, 3) == 0 && pom_ring_occupancy(3, 0, 3) == 3, "");
static_assert(pom_ring_occupancy(1, 4, 3) == 3 && pom_ring_advance(5, 3) == 0, "");
static_assert(pom_ring_advance_by(4, 3, 3) == 1 && pom_ring_advance_by(1, 3, 3) == 4, "");
static_assert(pom_ring_words(4, 3) == 28, "");
static_assert(pom_ring_entry_offset(4, 3, 5) == kRingWordEntries + 5, "");
// The kernels load write, read, capacity and entry words as one uvec4, and address
// entries (whose sizes are multiples of 4 words where they do) in uvec4s.
static_assert(kRingWordWrite % 4 == 0 && kRingWordRead == kRingWordWrite + 1 &&
                  kRingWordCapacity == kRingWordWrite + 2 && kRingWordEntryWords == kRingWordWrite + 3,
              "ring control words");
static_assert(kRingWordEntries % 4 == 0, "entries start at a multiple of 4 words");
}  // namespace pom::records
#endif

#endif  // POM_RING_LAYOUT_H
