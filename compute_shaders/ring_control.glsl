// A ring's control words (records/ring_layout.h: write, read, capacity and entry size,
// adjacent and 4-word aligned) as one uvec4, for kernels that view their ring buffer as
// uvec4s: on llvmpipe every storage access is a loop over the lanes, so the four words
// are one load instead of four.
#ifndef POM_RING_CONTROL_GLSL
#define POM_RING_CONTROL_GLSL

#include "records/ring_layout.h"

struct RingControl {
  uint write;
  uint read;
  uint capacity;
  uint entry_words;
};

// The uvec4 element of the ring at word offset `ring` that holds its control words.
uint pom_ring_control_element(uint ring) { return (ring + kRingWordWrite) >> 2; }

RingControl pom_ring_control(uvec4 words) {
  return RingControl(words[kRingWordWrite & 3u], words[kRingWordRead & 3u], words[kRingWordCapacity & 3u],
                     words[kRingWordEntryWords & 3u]);
}

uint pom_ring_control_used(RingControl c) { return pom_ring_occupancy(c.write, c.read, c.capacity); }

#endif  // POM_RING_CONTROL_GLSL
