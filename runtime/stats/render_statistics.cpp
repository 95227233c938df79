// Statistics records and their JSON form (render_statistics.h, docs/statistics.md).
#include "stats/render_statistics.h"

#include "stats/traffic_model.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace pom::stats {
namespace {

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

void write_ring_fill(std::ostringstream& o, const char* network, const RingFillWork& f) {
  o << ", \"" << network << "\": {\"rings\": " << f.rings << ", \"capacity\": " << f.capacity
    << ", \"high_water\": " << f.high_water << ", \"mean_high_water\": " << f.mean_high_water << "}";
}

void write_balance(std::ostringstream& o, const char* name, const std::vector<uint64_t>& values) {
  const Balance b = balance_of(values);
  o << "\"" << name << "\": {\"total\": " << b.total << ", \"min_over_average\": " << b.min_over_average
    << ", \"max_over_average\": " << b.max_over_average << "}";
}

template <typename Work, typename Field>
std::vector<uint64_t> column(const std::vector<Work>& units, Field field) {
  std::vector<uint64_t> v;
  for (const Work& w : units) v.push_back(w.*field);
  return v;
}

void write_units(std::ostringstream& o, const RenderPassRecord& p) {
  o << "\"rasterizers\": [";
  for (size_t i = 0; i < p.rasterizers.size(); ++i) {
    const RasterizerWork& w = p.rasterizers[i];
    o << (i ? ", " : "") << "{\"primitives\": " << w.primitives << ", \"quads\": " << w.quads
      << ", \"fragments\": " << w.fragments << ", \"stalls\": " << w.stalls << "}";
  }
  o << "],\n      \"textures\": [";
  for (size_t i = 0; i < p.textures.size(); ++i) {
    const TextureWork& w = p.textures[i];
    o << (i ? ", " : "") << "{\"quads\": " << w.quads << ", \"fragments\": " << w.fragments
      << ", \"killed_quads\": " << w.killed_quads << ", \"stalls\": " << w.stalls
      << ", \"texel_requests\": " << w.texel_requests << "}";
  }
  o << "],\n      \"fragments\": [";
  for (size_t i = 0; i < p.fragments.size(); ++i) {
    const FragmentWork& w = p.fragments[i];
    o << (i ? ", " : "") << "{\"quads\": " << w.quads << ", \"fragments\": " << w.fragments
      << ", \"passed\": " << w.passed << ", \"stalls\": " << w.stalls << "}";
  }
  o << "]";
}

template <typename Work>
uint64_t stall_total(const std::vector<Work>& units) {
  uint64_t t = 0;
  for (const Work& w : units) t += w.stalls;
  return t;
}

// Bytes of each traffic type; "total_bytes" is their sum.
void write_traffic(std::ostringstream& o, const TrafficWork& t) {
  o << "\"traffic\": {\"bytes_per_flit\": " << kFlitBytes << ", \"geometry_bytes\": " << t.geometry_flits * kFlitBytes
    << ", \"sequencer_bytes\": " << t.sequencer_flits * kFlitBytes << ", \"texture_bytes\": " << t.texture_flits * kFlitBytes
    << ", \"fragment_bytes\": " << t.fragment_flits * kFlitBytes << ", \"display_bytes\": " << t.display_flits * kFlitBytes
    << ", \"total_bytes\": " << t.total_flits() * kFlitBytes << ", \"geometry_ring_bytes\": " << t.geometry_ring_words * 4
    << "}";
}

}  // namespace

Balance balance_of(const std::vector<uint64_t>& per_unit) {
  Balance b;
  if (per_unit.empty()) return b;
  uint64_t lo = per_unit[0], hi = per_unit[0];
  for (uint64_t v : per_unit) {
    b.total += v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (b.total == 0) return b;
  const double average = double(b.total) / double(per_unit.size());
  b.min_over_average = double(lo) / average;
  b.max_over_average = double(hi) / average;
  return b;
}

RenderPassRecord& RenderStatistics::begin_pass(uint32_t width, uint32_t height) {
  RenderPassRecord r;
  r.index = static_cast<uint32_t>(passes_.size());
  r.frame = frame_;
  r.width = width;
  r.height = height;
  r.rendered_by_layer = true;
  r.rasterizers.resize(pipelines_);
  r.textures.resize(pipelines_);
  r.fragments.resize(pipelines_);
  passes_.push_back(std::move(r));
  return passes_.back();
}

void RenderStatistics::record_fallback(uint32_t width, uint32_t height, const std::string& reason) {
  RenderPassRecord r;
  r.index = static_cast<uint32_t>(passes_.size());
  r.frame = frame_;
  r.width = width;
  r.height = height;
  r.rendered_by_layer = false;
  r.fallback_reason = reason;
  passes_.push_back(std::move(r));
}

std::string RenderStatistics::to_json() const {
  std::ostringstream o;
  uint64_t layer_passes = 0, driver_passes = 0;
  std::vector<uint64_t> raster_total(pipelines_), texture_total(pipelines_), fragment_total(pipelines_),
      texel_total(pipelines_);
  TrafficWork traffic_total;
  for (const RenderPassRecord& p : passes_) {
    (p.rendered_by_layer ? layer_passes : driver_passes)++;
    if (p.rendered_by_layer) {
      traffic_total.geometry_flits += p.traffic.geometry_flits;
      traffic_total.sequencer_flits += p.traffic.sequencer_flits;
      traffic_total.texture_flits += p.traffic.texture_flits;
      traffic_total.fragment_flits += p.traffic.fragment_flits;
      traffic_total.display_flits += p.traffic.display_flits;
      traffic_total.geometry_ring_words += p.traffic.geometry_ring_words;
    }
    for (uint32_t i = 0; i < pipelines_ && p.rendered_by_layer; ++i) {
      raster_total[i] += p.rasterizers[i].fragments;
      texture_total[i] += p.textures[i].fragments;
      texel_total[i] += p.textures[i].texel_requests;
      fragment_total[i] += p.fragments[i].fragments;
    }
  }
  o << "{\n  \"schema\": \"pomegranate-stats/1\",\n  \"pipelines\": " << pipelines_
    << ",\n  \"architecture\": \"" << escaped(architecture_) << "\",\n  \"summary\": {\"render_passes\": " << passes_.size()
    << ", \"rendered_by_layer\": " << layer_passes << ", \"rendered_by_driver\": " << driver_passes << ", ";
  write_balance(o, "rasterizer_fragments", raster_total);
  o << ", ";
  write_balance(o, "texture_fragments", texture_total);
  o << ", ";
  write_balance(o, "texel_requests", texel_total);
  o << ", ";
  write_balance(o, "fragment_fragments", fragment_total);
  o << ", ";
  write_traffic(o, traffic_total);
  o << "},\n  \"render_passes\": [";
  for (size_t k = 0; k < passes_.size(); ++k) {
    const RenderPassRecord& p = passes_[k];
    o << (k ? "," : "") << "\n    {\"index\": " << p.index << ", \"frame\": " << p.frame << ", \"width\": " << p.width
      << ", \"height\": " << p.height << ", \"rendered_by\": \"" << (p.rendered_by_layer ? "layer" : "driver")
      << "\"";
    if (!p.rendered_by_layer) {
      o << ", \"fallback_reason\": \"" << escaped(p.fallback_reason) << "\"}";
      continue;
    }
    const GeometryWork& g = p.geometry;
    o << ",\n      \"geometry\": {\"draws\": " << g.draws << ", \"vertices\": " << g.vertices
      << ", \"input_primitives\": " << g.input_primitives << ", \"clipped\": " << g.clipped << ", \"culled\": " << g.culled
      << ", \"setup_primitives\": " << g.setup_primitives << ", \"subdivided\": " << g.subdivided
      << ", \"pieces\": " << g.pieces << "},\n      \"ordering\": {\"next_r\": " << p.next_r
      << ", \"barriers\": " << p.barriers << ", \"barrier_r\": " << p.barrier_r << ", \"barrier_f\": " << p.barrier_f
      << ", \"chain_next_r\": " << p.chain_next_r << ", \"state_copies\": " << p.state_copies
      << ", \"tile_copies\": " << p.tile_copies << "}, \"rounds\": " << p.rounds
      << ", \"submits\": " << p.submits << ",\n      ";
    write_traffic(o, p.traffic);
    if (p.parallel.contexts) {
      const ParallelWork& w = p.parallel;
      o << ",\n      \"parallel\": {\"contexts\": " << w.contexts << ", \"per_context\": [";
      for (size_t c = 0; c < w.per_context.size(); ++c)
        o << (c ? ", " : "") << "{\"draws\": " << w.per_context[c].draws << ", \"triangles\": " << w.per_context[c].triangles
          << "}";
      o << "], \"sequencer\": {\"start\": " << w.starts << ", \"yield\": " << w.yields << ", \"execute\": " << w.executes
        << ", \"flits\": " << w.sequencer_flits() << ", \"bytes\": " << w.sequencer_flits() * kFlitBytes
        << ", \"advance_context\": " << w.advances << ", \"await_context\": " << w.awaits
        << "}, \"granularity\": \"" << (w.block_granular ? "block" : "draw") << "\", \"order\": [";
      for (size_t i = 0; i < w.order.size(); ++i)
        o << (i ? ", " : "") << "[" << w.order[i].ctx << ", " << w.order[i].draw << ", " << w.order[i].first_block << ", "
          << w.order[i].blocks << "]";
      o << "]}";
    }
    const TimeWork& t = p.time;
    o << ",\n      \"time_ns\": {\"planning\": " << t.planning_ns << ", \"load\": " << t.load_ns
      << ", \"vertex_shading\": " << t.vertex_ns << ", \"geometry\": " << t.geometry_ns << ", \"machine\": " << t.machine_ns
      << ", \"machine_submits\": " << t.machine_submit_ns << ", \"display\": " << t.display_ns << ", \"wall\": " << t.wall_ns
      << ", \"cpu\": " << t.cpu_ns << ", \"kernels\": {";
    bool first_kernel = true;
    for (const auto& [name, ns] : t.kernel_ns) {
      o << (first_kernel ? "" : ", ") << "\"" << escaped(name) << "\": " << ns;
      first_kernel = false;
    }
    o << "}}";
    o << ",\n      \"rings\": {\"raster_stalls\": " << stall_total(p.rasterizers)
      << ", \"texture_stalls\": " << stall_total(p.textures) << ", \"fragment_stalls\": " << stall_total(p.fragments);
    write_ring_fill(o, "primitive", p.primitive_rings);
    write_ring_fill(o, "texture", p.texture_rings);
    write_ring_fill(o, "fragment", p.fragment_rings);
    o << "},\n      \"balance\": {";
    write_balance(o, "rasterizer_fragments", column(p.rasterizers, &RasterizerWork::fragments));
    o << ", ";
    write_balance(o, "texture_fragments", column(p.textures, &TextureWork::fragments));
    o << ", ";
    write_balance(o, "texel_requests", column(p.textures, &TextureWork::texel_requests));
    o << ", ";
    write_balance(o, "fragment_fragments", column(p.fragments, &FragmentWork::fragments));
    o << "},\n      ";
    write_units(o, p);
    o << "}";
  }
  o << "\n  ]\n}\n";
  return o.str();
}

bool RenderStatistics::write(const std::string& path, std::string* error) const {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) {
      *error = "cannot open " + temporary + " for writing";
      return false;
    }
    file << to_json();
    if (!file.flush()) {
      *error = "cannot write " + temporary;
      return false;
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    *error = "cannot rename " + temporary + " to " + path;
    return false;
  }
  return true;
}

}  // namespace pom::stats
