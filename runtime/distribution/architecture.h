// The parallel graphics architectures the layer can model (POMEGRANATE_ARCH): Pomegranate
// and the four it is compared with in the paper's section 5.4. They share the machine
// (rasterizers, texture processors, interleaved fragment processors, NextR ordering) and
// differ in how primitives are routed to rasterizers (their DistributionPolicy, see
// make_policy.h) and in which stage boundaries cross the network (NetworkModel, used by
// the traffic statistics, docs/statistics.md). Plain enum, no dependencies, so that the
// settings can name it.
#pragma once

#include <cstdint>

namespace pom::distribution {

enum class Architecture {
  pomegranate,              // blocks of <= 16 primitives / <= 4096 fragments, round-robin
  sort_first,               // 32x32 screen tiles; a primitive goes to the owners of its tiles
  sort_middle_tiled,        // the same tiles after object-space (round-robin) geometry
  sort_middle_interleaved,  // 2x2 tiles (the fragment interleave): nearly a broadcast
  sort_last,                // whole primitives round-robin, composited at the fragments
};

// Which paper packets travel over the network in an architecture, as opposed to staying
// inside one pipeline (a unit talking to its own pipeline's next unit).
struct NetworkModel {
  // Transformed vertices, NextR and state from the geometry units to the rasterizers.
  // Sort-first does T&L in the pipeline that owns the screen tile, after its own network
  // stage (pre-transform vertex blocks, counted instead); sort-last rasterizes in the
  // geometry unit's own pipeline.
  bool geometry_to_rasterizer = true;
  // Sort-first: blocks of 16 untransformed vertices from the DMA units to every pipeline
  // whose tiles the block's screen box overlaps.
  bool pre_transform_vertices = false;
  // Shaded quads from the texture processors to the fragment processors. In
  // sort-middle-interleaved the rasterizer of a 2x2 tile is in the pipeline of the
  // fragment processor that owns it, so fragments stay in their pipeline.
  bool texture_to_fragment = true;
};

inline const char* architecture_name(Architecture a) {
  switch (a) {
    case Architecture::pomegranate: return "pomegranate";
    case Architecture::sort_first: return "sort-first";
    case Architecture::sort_middle_tiled: return "sort-middle-tiled";
    case Architecture::sort_middle_interleaved: return "sort-middle-interleaved";
    case Architecture::sort_last: return "sort-last";
  }
  return "?";
}

inline NetworkModel network_model(Architecture a) {
  NetworkModel m;
  switch (a) {
    case Architecture::sort_first:
      m.geometry_to_rasterizer = false;
      m.pre_transform_vertices = true;
      break;
    case Architecture::sort_middle_interleaved:
      m.texture_to_fragment = false;
      break;
    case Architecture::sort_last:
      m.geometry_to_rasterizer = false;
      break;
    default:
      break;
  }
  return m;
}

// Tile edge of the screen partition of the sort-first and sort-middle architectures
// (paper 5.4: 32x32 tiles; interleaved: 2x2 tiles); 0 for the architectures that route
// by object space.
inline uint32_t architecture_tile_size(Architecture a) {
  switch (a) {
    case Architecture::sort_first:
    case Architecture::sort_middle_tiled: return 32;
    case Architecture::sort_middle_interleaved: return 2;
    default: return 0;
  }
}

}  // namespace pom::distribution
