// What one pass of the distribution processor hands the fragment machine, read on the CPU
// before any ring is touched:
//   - the record boundaries of every rasterizer's command stream (the machine pushes whole
//     records into the primitive rings as room allows), checked for malformed headers and
//     records larger than a primitive-ring entry, with the counts of the ordering records
//     the fragment processors must see (NextR, barriers, state broadcasts, end of pass);
//   - the primitive table of the fragment wrapper (runtime/shader/fragment_wrapper.h,
//     binding 2), indexed by packet sequence: each primitive packet
//     (records/ring_records.h) converted to the wrapper's record, i.e.
//       [0] flags (bit 0 front facing) [1] primitive id [2..3] 0
//       [4..6] z plane (a0 with the packet's depth offset added, dadx, dady) [7] 0
//       [8..10] 1/w plane [11..15] 0
//       then per input slot s and component c, at 16 + 16 s + 4 c: (a0, dadx, dady)
//     Slots the shader reads but the packet lacks are zero.
// The depth offset goes into the plane constant as quad_router.comp does: one fp32 add,
// skipped for an offset of 0 (so -0 stays -0), which is how llvmpipe biases z.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "distribution/distributor.h"
#include "shader/fragment_wrapper.h"

namespace pom::machine {

struct PassWork {
  // Word offset in stream r of each record, in stream order.
  std::vector<std::vector<uint32_t>> record_offsets;
  uint32_t packets = 0;           // primitive packets (= primitive-table entries)
  uint32_t max_record_words = 0;  // largest record of any stream
  // Ordering records as one fragment processor sees them: NextR over all streams (each
  // followed once), barriers and state broadcasts (one copy per stream each).
  uint32_t next_r = 0;
  uint32_t barriers = 0;
  uint32_t state_copies = 0;  // copies over all streams
  uint32_t end_of_pass = 0;   // BarrierF(EndOfPass) records in stream 0
};

// Scans the streams of `work`. Fails (false, reason in *error) on a record with a zero or
// overlong size, or one larger than `max_record_words`.
bool scan_pass(const distribution::Distributor& work, uint32_t max_record_words, PassWork* out, std::string* error);

// Writes the primitive table of the fragment wrapper whose layout is `layout` for the
// packets of `work` (scanned into `pass`) into `table` (pass.packets *
// layout.primitive_words() words, zeroed first): the varying slots the shader reads and,
// when it reads gl_PointCoord, a point's sprite planes (zeros for other primitives).
// Fails on a packet sequence outside the pass or a packet too short for its kind.
bool write_primitive_table(const distribution::Distributor& work, const PassWork& pass,
                           const shader::FragmentOutputLayout& layout, uint32_t* table, std::string* error);

}  // namespace pom::machine
