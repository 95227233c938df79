// Helpers of the geometry tests (see test_support.h).
#include "test_support.h"

#include <string>

namespace pom::test {

using geometry::PixelRect;

VertexBuffer::VertexBuffer(uint32_t varyings, uint32_t clip, uint32_t cull,
                           uint32_t interpolation) {
  layout.clip_count = clip;
  layout.cull_count = cull;
  layout.varying_count = varyings;
  for (uint32_t i = 0; i < varyings; ++i) layout.interpolation[i] = interpolation;
}

uint32_t VertexBuffer::add(float x, float y, float z, float w) {
  const uint32_t index = count();
  words.resize(words.size() + layout.stride(), 0.0f);
  float* v = vertex(index);
  v[0] = x;
  v[1] = y;
  v[2] = z;
  v[3] = w;
  v[rec::kVertexWordPointSize] = 1.0f;
  for (uint32_t s = 0; s < layout.varying_count; ++s) {
    float* a = varying(index, s);
    a[0] = x + float(s);
    a[1] = y;
    a[2] = z;
    a[3] = w;
  }
  return index;
}

uint32_t VertexBuffer::add_window(float wx, float wy, float wz, float w, uint32_t width,
                                  uint32_t height) {
  // Inverse of the viewport transform for viewport (0, 0, width, height), depth 0..1.
  const float nx = (wx - 0.5f * width) / (0.5f * width);
  const float ny = (wy - 0.5f * height) / (0.5f * height);
  return add(nx * w, ny * w, wz * w, w);
}

geometry::DrawInput VertexBuffer::draw(geometry::Topology topology) const {
  geometry::DrawInput d;
  d.vertices = words.data();
  d.vertex_count = count();
  d.layout = layout;
  d.topology = topology;
  return d;
}

geometry::RasterState full_state(uint32_t width, uint32_t height) {
  geometry::RasterState s;
  s.viewport = {0, 0, float(width), float(height), 0, 1};
  s.scissor_width = width;
  s.scissor_height = height;
  s.framebuffer_width = width;
  s.framebuffer_height = height;
  return s;
}

std::unique_ptr<distribution::Distributor> make_distributor(
    uint32_t rasterizers, const geometry::GeometryConfig& config) {
  return std::make_unique<distribution::Distributor>(
      rasterizers, std::make_unique<distribution::PomegranatePolicy>(config));
}

std::vector<Record> decode_stream(const distribution::CommandStream& stream) {
  std::vector<Record> out;
  size_t at = 0;
  while (at < stream.size()) {
    Record r;
    const uint32_t header = stream.data()[at];
    r.type = rec::pom_header_type(header);
    r.size = rec::pom_header_size(header);
    r.offset = static_cast<uint32_t>(at);
    r.words = stream.data() + at;
    if (r.size == 0 || at + r.size > stream.size()) {
      r.type = 0;  // malformed
      out.push_back(r);
      break;
    }
    out.push_back(r);
    at += r.size;
  }
  return out;
}

Packet packet_from(const Record& r, uint32_t rasterizer) {
  Packet p;
  p.rasterizer = rasterizer;
  p.words = r.words;
  p.size = r.size;
  p.sequence = r.words[rec::kPrimWordSequence];
  p.primitive_id = r.words[rec::kPrimWordPrimitiveId];
  const uint32_t flags = rec::pom_header_flags(r.words[0]);
  p.kind = flags & rec::kPrimKindMask;
  p.front = (flags & rec::kPrimFlagFrontFacing) != 0;
  p.box.x0 = int32_t(rec::pom_unpack_x(r.words[rec::kPrimWordBoxMin]));
  p.box.y0 = int32_t(rec::pom_unpack_y(r.words[rec::kPrimWordBoxMin]));
  p.box.x1 = int32_t(rec::pom_unpack_x(r.words[rec::kPrimWordBoxMax]));
  p.box.y1 = int32_t(rec::pom_unpack_y(r.words[rec::kPrimWordBoxMax]));
  return p;
}

ChainWalk follow_chain(const distribution::Distributor& d) {
  ChainWalk walk;
  const uint32_t n = d.rasterizer_count();
  std::vector<std::vector<Record>> streams(n);
  for (uint32_t r = 0; r < n; ++r) streams[r] = decode_stream(d.stream(r));
  std::vector<size_t> position(n, 0);
  uint32_t current = d.first_rasterizer();
  uint32_t block = 0;
  walk.blocks_primitives.push_back(0);
  size_t guard = 0;
  for (;;) {
    if (++guard > 100000000) {
      walk.ok = false;
      walk.error = "chain does not end";
      return walk;
    }
    if (position[current] >= streams[current].size()) {
      walk.ok = false;
      walk.error = "stream " + std::to_string(current) + " ended without BarrierF(EndOfPass)";
      return walk;
    }
    const Record& r = streams[current][position[current]++];
    switch (r.type) {
      case rec::kRecordPrimitive:
        walk.packets.push_back(packet_from(r, current));
        ++walk.blocks_primitives[block];
        break;
      case rec::kRecordNextR:
        current = r.words[1];
        if (current >= n) {
          walk.ok = false;
          walk.error = "NextR names rasterizer " + std::to_string(current);
          return walk;
        }
        walk.blocks_primitives.push_back(0);
        ++block;
        break;
      case rec::kRecordState:
        ++walk.states_seen;
        break;
      case rec::kRecordBarrierR:
      case rec::kRecordBarrierF: {
        const uint32_t sequence = r.words[1];
        // Consume the same barrier everywhere else; only states may precede it there.
        for (uint32_t o = 0; o < n; ++o) {
          if (o == current) continue;
          for (;;) {
            if (position[o] >= streams[o].size()) {
              walk.ok = false;
              walk.error = "barrier copy missing in stream " + std::to_string(o);
              return walk;
            }
            const Record& q = streams[o][position[o]++];
            if (q.type == r.type && q.words[1] == sequence) break;
            if (q.type != rec::kRecordState) {
              walk.ok = false;
              walk.error = "record of type " + std::to_string(q.type) + " before a barrier copy";
              return walk;
            }
          }
        }
        ++walk.barriers;
        if (r.type == rec::kRecordBarrierF && r.words[3] == rec::kBarrierActionEndOfPass) {
          for (uint32_t o = 0; o < n; ++o)
            if (position[o] != streams[o].size()) {
              walk.ok = false;
              walk.error = "records after the end of the pass";
            }
          return walk;
        }
        current = r.words[2];
        break;
      }
      default:
        walk.ok = false;
        walk.error = "unknown or malformed record";
        return walk;
    }
  }
}

int64_t edge_value(const uint32_t* packet, uint32_t plane, int32_t x, int32_t y) {
  const uint32_t* p = packet + rec::kPrimWordPlanes + rec::kPlaneWords * plane;
  const int64_t c = int64_t(uint64_t(p[0]) | (uint64_t(p[1]) << 32));
  const int32_t dcdx = int32_t(p[2]);
  const int32_t dcdy = int32_t(p[3]);
  return c - int64_t(dcdx) * x + int64_t(dcdy) * y;
}

std::vector<std::pair<int32_t, int32_t>> packet_coverage(const Packet& p) {
  std::vector<std::pair<int32_t, int32_t>> out;
  for (int32_t y = p.box.y0; y <= p.box.y1; ++y)
    for (int32_t x = p.box.x0; x <= p.box.x1; ++x) {
      bool inside = true;
      for (uint32_t k = 0; k < rec::kPrimPlaneCount; ++k)
        inside &= edge_value(p.words, k, x, y) > 0;
      if (inside) out.emplace_back(x, y);
    }
  return out;
}

double plane_at(const float* plane3, int32_t x, int32_t y) {
  return double(plane3[0]) + double(plane3[1]) * x + double(plane3[2]) * y;
}

DrawResult run_one_draw(const geometry::DrawInput& draw, const geometry::RasterState& state,
                        uint32_t rasterizers, const geometry::GeometryConfig& config) {
  DrawResult result;
  result.distributor = make_distributor(rasterizers, config);
  distribution::Distributor& d = *result.distributor;
  geometry::GeometryStage stage(config);
  d.begin_pass();
  result.status = stage.run_draw(draw, state, d);
  d.end_pass();
  result.counters = stage.counters();
  result.walk = follow_chain(d);
  return result;
}

}  // namespace pom::test
