// Ring operations for the stage kernels, on the layout of records/ring_layout.h.
// Include after defining POM_RING_WORDS as the name of a `uint[]` member of a storage
// buffer that holds the rings, e.g.
//   layout(std430, binding = 0) buffer Rings { uint words[]; } rings;
//   #define POM_RING_WORDS rings.words
// A ring has one producer and one consumer (one invocation each, per dispatch); the
// dispatches of a round are separated by pipeline barriers, so plain loads and stores
// suffice.
#ifndef POM_RING_ACCESS_GLSL
#define POM_RING_ACCESS_GLSL

#include "records/ring_layout.h"

uint pom_ring_capacity(uint ring) { return POM_RING_WORDS[ring + kRingWordCapacity]; }

uint pom_ring_used(uint ring) {
  return pom_ring_occupancy(POM_RING_WORDS[ring + kRingWordWrite], POM_RING_WORDS[ring + kRingWordRead],
                            pom_ring_capacity(ring));
}

uint pom_ring_free(uint ring) { return pom_ring_capacity(ring) - pom_ring_used(ring); }

// Word offset of the entry at the write position (the caller checked pom_ring_free > 0).
uint pom_ring_write_entry(uint ring) {
  return ring + pom_ring_entry_offset(POM_RING_WORDS[ring + kRingWordWrite], pom_ring_capacity(ring),
                                     POM_RING_WORDS[ring + kRingWordEntryWords]);
}

void pom_ring_commit_write(uint ring) {
  uint capacity = pom_ring_capacity(ring);
  uint write = pom_ring_advance(POM_RING_WORDS[ring + kRingWordWrite], capacity);
  POM_RING_WORDS[ring + kRingWordWrite] = write;
  POM_RING_WORDS[ring + kRingWordHighWater] =
      pom_ring_high_water(POM_RING_WORDS[ring + kRingWordHighWater], write, POM_RING_WORDS[ring + kRingWordRead], capacity);
}

// Word offset of the entry at the read position (the caller checked pom_ring_used > 0).
uint pom_ring_read_entry(uint ring) {
  return ring + pom_ring_entry_offset(POM_RING_WORDS[ring + kRingWordRead], pom_ring_capacity(ring),
                                     POM_RING_WORDS[ring + kRingWordEntryWords]);
}

void pom_ring_commit_read(uint ring) {
  POM_RING_WORDS[ring + kRingWordRead] = pom_ring_advance(POM_RING_WORDS[ring + kRingWordRead],
                                                          pom_ring_capacity(ring));
}

#endif  // POM_RING_ACCESS_GLSL
