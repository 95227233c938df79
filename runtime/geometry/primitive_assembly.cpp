// Input validation and the non-template helpers of primitive assembly.
#include "geometry/primitive_assembly.h"

#include <string>

namespace pom::geometry {

uint32_t vertices_per_primitive(Topology topology) {
  switch (topology) {
    case Topology::point_list:
      return 1;
    case Topology::line_list:
    case Topology::line_strip:
      return 2;
    case Topology::triangle_list:
    case Topology::triangle_strip:
    case Topology::triangle_fan:
      return 3;
    default:
      return 0;
  }
}

bool topology_supported(Topology topology) { return vertices_per_primitive(topology) != 0; }

namespace {

template <typename Index>
Status check_indices(const DrawInput& draw) {
  if (draw.index_positional) {
    if (draw.index_count > draw.vertex_count)
      return Status::error(StatusCode::index_out_of_range,
                           std::to_string(draw.index_count) + " index positions but only " +
                               std::to_string(draw.vertex_count) + " vertices were shaded");
    return Status::success();
  }
  const Index* indices = static_cast<const Index*>(draw.indices);
  const Index restart_value = static_cast<Index>(~Index(0));
  for (uint32_t i = 0; i < draw.index_count; ++i) {
    const Index raw = indices[i];
    if (draw.primitive_restart && raw == restart_value) continue;
    const int64_t slot = int64_t(raw) + draw.index_bias;
    if (slot < 0 || slot >= int64_t(draw.vertex_count)) {
      return Status::error(StatusCode::index_out_of_range,
                           "index " + std::to_string(uint64_t(raw)) + " at position " +
                               std::to_string(i) + " plus bias " + std::to_string(draw.index_bias) +
                               " names vertex " + std::to_string(slot) + ", but only " +
                               std::to_string(draw.vertex_count) + " vertices were shaded");
    }
  }
  return Status::success();
}

}  // namespace

Status validate_draw_input(const DrawInput& draw) {
  if (!topology_supported(draw.topology))
    return Status::error(StatusCode::unsupported, std::string("topology ") +
                                                      topology_name(draw.topology) +
                                                      " is not supported by the geometry stage");
  if (!draw.layout.valid())
    return Status::error(StatusCode::invalid_argument,
                         "vertex layout is invalid (more than 8 clip+cull distances, more than 32 "
                         "varying slots, or an unknown interpolation mode)");
  if (draw.vertex_count > 0 && draw.vertices == nullptr)
    return Status::error(StatusCode::invalid_argument, "vertex buffer is null");
  if (draw.index_type == IndexType::none) return Status::success();
  if (draw.index_count > 0 && draw.indices == nullptr)
    return Status::error(StatusCode::invalid_argument, "index buffer is null");
  switch (draw.index_type) {
    case IndexType::uint8:
      return check_indices<uint8_t>(draw);
    case IndexType::uint16:
      return check_indices<uint16_t>(draw);
    case IndexType::uint32:
      return check_indices<uint32_t>(draw);
    default:
      return Status::error(StatusCode::invalid_argument, "unknown index type");
  }
}

namespace {

template <typename Fetch>
void collect(const DrawInput& draw, const Fetch& fetch, bool provoking_last, std::vector<AssembledPrimitive>& out) {
  const uint32_t length = assembly_length(draw);
  switch (vertices_per_primitive(draw.topology)) {
    case 1:
      assemble_points(length, fetch, [&](uint32_t id, uint32_t a) {
        out.push_back({id, {a, kRestart, kRestart}});
      });
      break;
    case 2:
      assemble_lines(draw.topology, length, fetch, [&](uint32_t id, uint32_t a, uint32_t b, bool) {
        out.push_back({id, {a, b, kRestart}});
      });
      break;
    case 3:
      assemble_triangles(
          draw.topology, length, fetch,
          [&](uint32_t id, uint32_t a, uint32_t b, uint32_t c) { out.push_back({id, {a, b, c}}); },
          provoking_last);
      break;
    default:
      break;
  }
}

}  // namespace

std::vector<AssembledPrimitive> assemble_all(const DrawInput& draw, bool provoking_last) {
  std::vector<AssembledPrimitive> out;
  with_fetch(draw, [&](const auto& fetch) { collect(draw, fetch, provoking_last, out); });
  return out;
}

const char* status_code_name(StatusCode code) {
  switch (code) {
    case StatusCode::ok:
      return "ok";
    case StatusCode::invalid_argument:
      return "invalid_argument";
    case StatusCode::index_out_of_range:
      return "index_out_of_range";
    case StatusCode::unsupported:
      return "unsupported";
    case StatusCode::out_of_range:
      return "out_of_range";
  }
  return "?";
}

const char* topology_name(Topology topology) {
  switch (topology) {
    case Topology::point_list:
      return "point_list";
    case Topology::line_list:
      return "line_list";
    case Topology::line_strip:
      return "line_strip";
    case Topology::triangle_list:
      return "triangle_list";
    case Topology::triangle_strip:
      return "triangle_strip";
    case Topology::triangle_fan:
      return "triangle_fan";
    case Topology::line_list_with_adjacency:
      return "line_list_with_adjacency";
    case Topology::line_strip_with_adjacency:
      return "line_strip_with_adjacency";
    case Topology::triangle_list_with_adjacency:
      return "triangle_list_with_adjacency";
    case Topology::triangle_strip_with_adjacency:
      return "triangle_strip_with_adjacency";
    case Topology::patch_list:
      return "patch_list";
  }
  return "?";
}

}  // namespace pom::geometry
