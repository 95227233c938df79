// Primitive assembly: turns a draw's vertex sequence (0..n-1, or indices of 8, 16 or 32
// bits, with primitive restart) into points, lines and triangles in API order, with the
// vertex order llvmpipe gives them (lp_setup_vbuf.c; the draw module's decomposition is
// the same). First vertex provoking:
//   triangle strip  k even (k, k+1, k+2), k odd (k, k+2, k+1)
//   triangle fan    (k+1, k+2, 0)        -- the first non-spoke vertex provokes
// last vertex provoking (`provoking_last`):
//   triangle strip  k even (k, k+1, k+2), k odd (k+1, k, k+2)
//   triangle fan    (0, k+1, k+2)        -- the last non-spoke vertex provokes
//   line strip      (k, k+1) in both
// Primitive restart ends the current strip / fan / unfinished list primitive; the
// primitive number (gl_PrimitiveID) keeps counting across restarts.
//
// With DrawInput::index_positional the vertices were shaded per index position, so the
// slot of position i is i and the indices only mark restarts.
//
// The templates take a `fetch(i)` returning the vertex slot of position i or kRestart,
// and an emitter called once per primitive; validate_indices() must have accepted the
// draw first, so fetching never goes out of bounds.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/geometry_types.h"

namespace pom::geometry {

constexpr uint32_t kRestart = 0xffffffffu;

// Vertices per primitive of a topology the stage supports (1, 2 or 3), 0 otherwise.
uint32_t vertices_per_primitive(Topology topology);
bool topology_supported(Topology topology);

// Checks buffers, counts and every index (plus bias) against the vertex count.
Status validate_draw_input(const DrawInput& draw);

// Number of positions a draw assembles (index_count, or vertex_count without indices).
inline uint32_t assembly_length(const DrawInput& draw) {
  return draw.index_type == IndexType::none ? draw.vertex_count : draw.index_count;
}

// Fetchers for the three index widths and the non-indexed case.
template <typename Index>
struct IndexedFetch {
  const Index* indices;
  int64_t bias;
  bool restart;
  uint32_t operator()(uint32_t i) const {
    const Index raw = indices[i];
    if (restart && raw == static_cast<Index>(~Index(0))) return kRestart;
    return static_cast<uint32_t>(int64_t(raw) + bias);
  }
};
template <typename Index>
struct PositionalFetch {
  const Index* indices;
  bool restart;
  uint32_t operator()(uint32_t i) const {
    return restart && indices[i] == static_cast<Index>(~Index(0)) ? kRestart : i;
  }
};
struct LinearFetch {
  uint32_t operator()(uint32_t i) const { return i; }
};

template <typename Index, typename Visit>
void with_index_fetch(const DrawInput& draw, Visit& visit) {
  const Index* indices = static_cast<const Index*>(draw.indices);
  if (draw.index_positional)
    visit(PositionalFetch<Index>{indices, draw.primitive_restart});
  else
    visit(IndexedFetch<Index>{indices, draw.index_bias, draw.primitive_restart});
}

template <typename Fetch, typename Emit>
void assemble_triangles(Topology topology, uint32_t length, const Fetch& fetch, Emit&& emit,
                        bool provoking_last = false) {
  uint32_t prim = 0;
  uint32_t v[3];
  uint32_t have = 0;  // vertices collected since the last restart (capped)
  uint32_t k = 0;     // triangle number since the last restart (strip parity)
  uint32_t fan_centre = 0;
  for (uint32_t i = 0; i < length; ++i) {
    const uint32_t s = fetch(i);
    if (s == kRestart) {
      have = 0;
      k = 0;
      continue;
    }
    switch (topology) {
      case Topology::triangle_list:
        v[have++] = s;
        if (have == 3) {
          emit(prim++, v[0], v[1], v[2]);
          have = 0;
        }
        break;
      case Topology::triangle_strip:
        if (have < 2) {
          v[have++] = s;
        } else {
          if ((k & 1) && provoking_last)
            emit(prim++, v[1], v[0], s);
          else if (k & 1)
            emit(prim++, v[0], s, v[1]);
          else
            emit(prim++, v[0], v[1], s);
          v[0] = v[1];
          v[1] = s;
          ++k;
        }
        break;
      case Topology::triangle_fan:
        if (have == 0) {
          fan_centre = s;
          have = 1;
        } else if (have == 1) {
          v[1] = s;
          have = 2;
        } else {
          if (provoking_last)
            emit(prim++, fan_centre, v[1], s);
          else
            emit(prim++, v[1], s, fan_centre);
          v[1] = s;
        }
        break;
      default:
        return;
    }
  }
}

// emit(id, a, b, first): `first` for a line that starts the stipple pattern anew (every
// line of a list, the first of each strip: the draw module's DRAW_PIPE_RESET_STIPPLE).
template <typename Fetch, typename Emit>
void assemble_lines(Topology topology, uint32_t length, const Fetch& fetch, Emit&& emit) {
  uint32_t prim = 0;
  uint32_t previous = 0;
  bool have = false;
  bool first = true;
  for (uint32_t i = 0; i < length; ++i) {
    const uint32_t s = fetch(i);
    if (s == kRestart) {
      have = false;
      continue;
    }
    if (!have) {
      previous = s;
      have = true;
      first = true;
      continue;
    }
    emit(prim++, previous, s, first);
    first = false;
    if (topology == Topology::line_strip)
      previous = s;
    else
      have = false;
  }
}

template <typename Fetch, typename Emit>
void assemble_points(uint32_t length, const Fetch& fetch, Emit&& emit) {
  uint32_t prim = 0;
  for (uint32_t i = 0; i < length; ++i) {
    const uint32_t s = fetch(i);
    if (s != kRestart) emit(prim++, s);
  }
}

// Calls `visit(fetch)` with the fetcher the draw's index type and mode need.
template <typename Visit>
void with_fetch(const DrawInput& draw, Visit&& visit) {
  switch (draw.index_type) {
    case IndexType::none:
      visit(LinearFetch{});
      return;
    case IndexType::uint8:
      with_index_fetch<uint8_t>(draw, visit);
      return;
    case IndexType::uint16:
      with_index_fetch<uint16_t>(draw, visit);
      return;
    case IndexType::uint32:
      with_index_fetch<uint32_t>(draw, visit);
      return;
  }
}

// Convenience for tests and tools: the assembled primitives of a validated draw, each as
// { primitive id, v0, v1, v2 } (unused vertices are kRestart), in the order of the given
// provoking-vertex mode.
struct AssembledPrimitive {
  uint32_t id;
  uint32_t v[3];
};
std::vector<AssembledPrimitive> assemble_all(const DrawInput& draw, bool provoking_last = false);

}  // namespace pom::geometry
