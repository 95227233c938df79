// Reading a distributor pass for the fragment machine (pass_work.h).
#include "machine/pass_work.h"

#include <algorithm>
#include <cstring>
#include <sstream>

#include "records/ring_records.h"
#include "shader/fragment_wrapper.h"

namespace pom::machine {

namespace rec = pom::records;

bool scan_pass(const distribution::Distributor& work, uint32_t max_record_words, PassWork* out, std::string* error) {
  const uint32_t n = work.rasterizer_count();
  *out = PassWork{};
  out->record_offsets.resize(n);
  out->packets = work.packets_in_pass();
  for (uint32_t r = 0; r < n; ++r) {
    const distribution::CommandStream& s = work.stream(r);
    for (size_t at = 0; at < s.size();) {
      const uint32_t header = s.data()[at];
      const uint32_t size = rec::pom_header_size(header);
      if (size == 0 || at + size > s.size()) {
        std::ostringstream msg;
        msg << "stream " << r << ": malformed record header 0x" << std::hex << header << std::dec << " at word " << at;
        *error = msg.str();
        return false;
      }
      if (size > max_record_words) {
        std::ostringstream msg;
        msg << "stream " << r << ": record of " << size << " words at word " << at << " exceeds the primitive ring's "
            << max_record_words << "-word entries (FragmentMachineConfig::max_primitive_words)";
        *error = msg.str();
        return false;
      }
      out->record_offsets[r].push_back(static_cast<uint32_t>(at));
      out->max_record_words = std::max(out->max_record_words, size);
      const uint32_t type = rec::pom_header_type(header);
      if (type == rec::kRecordNextR) ++out->next_r;
      if (type == rec::kRecordState) ++out->state_copies;
      if ((type == rec::kRecordBarrierR || type == rec::kRecordBarrierF) && r == 0) {
        ++out->barriers;
        if (size >= rec::kBarrierWords && s.data()[at + 3] == rec::kBarrierActionEndOfPass) ++out->end_of_pass;
      }
      at += size;
    }
  }
  return true;
}

namespace {

float as_float(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}
uint32_t as_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// One packet into its wrapper record (shader/fragment_wrapper.h, binding 2); `slots`
// varying slots in the packet.
void convert_packet(const uint32_t* packet, uint32_t slots, bool point, const shader::FragmentOutputLayout& layout,
                    uint32_t* record) {
  const uint32_t input_slots = layout.input_slots;
  const uint32_t flags = rec::pom_header_flags(packet[rec::kPrimWordHeader]);
  record[0] = (flags & rec::kPrimFlagFrontFacing) ? 1u : 0u;
  record[1] = packet[rec::kPrimWordPrimitiveId];
  uint32_t z0 = packet[rec::kPrimWordZPlane];
  const float offset = as_float(packet[rec::kPrimWordDepthOffset]);
  if (offset != 0.0f) z0 = as_bits(as_float(z0) + offset);
  record[4] = z0;
  record[5] = packet[rec::kPrimWordZPlane + 1];
  record[6] = packet[rec::kPrimWordZPlane + 2];
  for (uint32_t k = 0; k < 3; ++k) record[8 + k] = packet[rec::kPrimWordWPlane + k];
  for (uint32_t s = 0; s < std::min(slots, input_slots); ++s) {
    const uint32_t* slot = packet + rec::kPrimWordVaryings + s * rec::kVaryingSlotWords;
    uint32_t* out = record + shader::kFragmentPrimitiveHeaderWords + 16 * s;
    for (uint32_t c = 0; c < 4; ++c) {
      out[4 * c + 0] = slot[c];      // a0
      out[4 * c + 1] = slot[4 + c];  // dadx
      out[4 * c + 2] = slot[8 + c];  // dady
    }
  }
  if (point && layout.point_coord) {
    const uint32_t* sprite = packet + rec::kPrimWordVaryings + slots * rec::kVaryingSlotWords;
    std::memcpy(record + layout.point_coord_word(), sprite, sizeof(uint32_t) * rec::kPointCoordWords);
  }
}

}  // namespace

bool write_primitive_table(const distribution::Distributor& work, const PassWork& pass,
                           const shader::FragmentOutputLayout& layout, uint32_t* table, std::string* error) {
  const uint32_t words = layout.primitive_words();
  std::memset(table, 0, sizeof(uint32_t) * size_t(pass.packets) * words);
  for (uint32_t r = 0; r < pass.record_offsets.size(); ++r) {
    const uint32_t* data = work.stream(r).data();
    for (uint32_t at : pass.record_offsets[r]) {
      const uint32_t* packet = data + at;
      if (rec::pom_header_type(packet[0]) != rec::kRecordPrimitive) continue;
      const uint32_t size = rec::pom_header_size(packet[0]);
      const uint32_t kind = rec::pom_header_flags(packet[0]) & rec::kPrimKindMask;
      const uint32_t extra = kind == rec::kPrimKindPoint ? rec::kPointCoordWords : 0u;
      const uint32_t sequence = size > rec::kPrimWordSequence ? packet[rec::kPrimWordSequence] : UINT32_MAX;
      if (size < rec::kPrimFixedWords + extra || sequence >= pass.packets) {
        std::ostringstream msg;
        msg << "stream " << r << ": primitive packet at word " << at << " of " << size << " words, sequence " << sequence
            << ", does not fit a pass of " << pass.packets << " packets";
        *error = msg.str();
        return false;
      }
      const uint32_t slots = (size - rec::kPrimFixedWords - extra) / rec::kVaryingSlotWords;
      convert_packet(packet, slots, kind == rec::kPrimKindPoint, layout, table + size_t(sequence) * words);
    }
  }
  return true;
}

}  // namespace pom::machine
