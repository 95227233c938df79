// The geometry stage's per-draw loop (see geometry_stage.h): validation, per-vertex
// transform, assembly, and for each primitive cull distances -> clipping -> draw-module
// cull -> setup -> subdivision -> distribution. The hot path (an unclipped primitive)
// allocates nothing and copies no vertex data.
#include "geometry/geometry_stage.h"

#include <cmath>
#include <cstring>
#include <string>

#include "geometry/primitive_assembly.h"
#include "geometry/primitive_setup.h"
#include "geometry/subdivision.h"
#include "geometry/unfilled_offset.h"
#include "records/ring_records.h"

namespace pom::geometry {

namespace rec = pom::records;

namespace {

constexpr uint32_t kMaxFramebuffer = 16384;  // lavapipe maxFramebufferWidth / Height
constexpr float kMaxViewportDimension = 16384.0f;
constexpr float kViewportBound = 32768.0f;  // viewportBoundsRange

// PIPE_FACE_* bits.
uint32_t face_bits(CullMode mode) {
  switch (mode) {
    case CullMode::none:
      return 0;
    case CullMode::front:
      return 1;
    case CullMode::back:
      return 2;
    case CullMode::front_and_back:
      return 3;
  }
  return 0;
}

inline bool cull_distance_out(float d) { return d < 0.0f || !std::isfinite(d); }

}  // namespace

GeometryStage::GeometryStage(const GeometryConfig& config)
    : config_(config),
      scratch_packet_(rec::pom_prim_packet_words(rec::kPrimKindPoint, rec::kMaxVaryingSlots)) {}

Status GeometryStage::check_state(const DrawInput& draw, const RasterState& state) const {
  if (!config_.valid())
    return Status::error(
        StatusCode::invalid_argument,
        "geometry config is invalid (limits must be >= 1, stamp size even, 2..16384)");
  const bool lines = vertices_per_primitive(draw.topology) == 2 ||
                     (vertices_per_primitive(draw.topology) == 3 && state.polygon_mode == PolygonMode::line);
  if (lines) {
    if (state.line_mode == LineMode::rectangular_smooth)
      return Status::error(StatusCode::unsupported, "smooth line rasterization is not implemented");
    if (state.line_stipple_enable && state.polygon_mode == PolygonMode::line &&
        vertices_per_primitive(draw.topology) == 3)
      return Status::error(StatusCode::unsupported, "stippled polygon-mode lines are not implemented");
    if (state.line_stipple_enable && state.line_width > 1.0f)
      return Status::error(StatusCode::unsupported, "wide stippled lines are not implemented");
    // The stipple stage interpolates every output of a dash's new ends, flat ones too.
    for (uint32_t i = 0; state.line_stipple_enable && i < draw.layout.varying_count; ++i)
      if (draw.layout.interpolation[i] == rec::kInterpFlat)
        return Status::error(StatusCode::unsupported, "stippled lines with flat varyings are not implemented");
  }
  if (state.framebuffer_width > kMaxFramebuffer || state.framebuffer_height > kMaxFramebuffer)
    return Status::error(StatusCode::out_of_range,
                         "framebuffer larger than 16384 pixels: fixed-point setup would overflow");
  const Viewport& v = state.viewport;
  const bool finite = std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.width) &&
                      std::isfinite(v.height) && std::isfinite(v.min_depth) &&
                      std::isfinite(v.max_depth);
  if (!finite)
    return Status::error(StatusCode::invalid_argument, "viewport has a non-finite value");
  if (std::fabs(v.width) > kMaxViewportDimension || std::fabs(v.height) > kMaxViewportDimension ||
      std::fabs(v.x) > kViewportBound || std::fabs(v.y) > kViewportBound)
    return Status::error(StatusCode::out_of_range,
                         "viewport beyond maxViewportDimensions / viewportBoundsRange");
  return Status::success();
}

Status GeometryStage::run_draw(const DrawInput& draw, const RasterState& state,
                               distribution::Distributor& out) {
  Status status = validate_draw_input(draw);
  if (!status.ok()) return status;
  status = check_state(draw, state);
  if (!status.ok()) return status;
  if (state.rasterizer_discard) return Status::success();

  out_ = &out;
  vertices_ = draw.vertices;
  stride_ = draw.layout.stride();
  varyings_offset_ = draw.layout.varyings_offset();
  cull_offset_ = draw.layout.cull_offset();
  cull_count_ = draw.layout.cull_count;
  pipeline_for_all_ = cull_count_ > 0;
  draw_cull_mode_ = state.cull_mode;
  front_ccw_ = state.front_face == FrontFace::counter_clockwise;
  polygon_mode_ = vertices_per_primitive(draw.topology) == 3 ? state.polygon_mode : PolygonMode::fill;
  unfilled_keeps_facing_ = state.unfilled_keeps_facing;
  offset_unfilled_ = polygon_mode_ != PolygonMode::fill && state.depth_bias_enable;
  provoking_last_ = state.provoking_vertex == ProvokingVertex::last;

  const ViewportTransform viewport =
      make_viewport_transform(state.viewport, state.depth_zero_to_one);
  ctx_ = SetupContext{};
  ctx_.pixel_offset = 0.5f;
  ctx_.ccw_is_front = front_ccw_;
  ctx_.cull_mode = state.cull_mode;
  ctx_.draw_region = compute_draw_region(state, viewport);
  ctx_.varying_count = draw.layout.varying_count;
  for (uint32_t i = 0; i < draw.layout.varying_count; ++i)
    ctx_.interpolation[i] = draw.layout.interpolation[i];
  set_depth_bias(ctx_, state);
  ctx_.line_width = state.line_width;
  ctx_.provoking_last = provoking_last_;
  ctx_.rectangular_lines = state.line_mode != LineMode::bresenham;
  stipple_ = state.line_stipple_enable && vertices_per_primitive(draw.topology) == 2;
  stipple_factor_ = state.line_stipple_factor ? state.line_stipple_factor : 1;
  stipple_pattern_ = state.line_stipple_pattern;
  stipple_counter_ = 0;
  clipper_.configure(draw.layout, viewport, state.depth_zero_to_one);

  ClipTestSettings clip;
  clip.clip_z = state.depth_clip_enable;
  clip.depth_zero_to_one = state.depth_zero_to_one;
  clip.clip_distance_count = draw.layout.clip_count;
  if (transformed_.size() < draw.vertex_count) transformed_.resize(draw.vertex_count);
  deferred_status_ = Status::success();
  viewport_index_word_ = 0;
  if (draw.layout.viewport_index) {
    transform_by_viewport_index(draw, state, clip);
  } else {
    transform_vertices(draw.vertices, draw.vertex_count, draw.layout, viewport, clip,
                       transformed_.data());
  }

  with_fetch(draw, [&](const auto& fetch) { run_assembly(draw, fetch); });
  out_ = nullptr;
  return deferred_status_;
}

namespace {

constexpr uint32_t kPipeMaxViewports = 16;

// draw_clamp_viewport_idx / lp_clamp_viewport_idx (the index read as unsigned).
uint32_t clamp_viewport_index(const float* vertex, uint32_t word) {
  uint32_t index;
  std::memcpy(&index, vertex + word, sizeof index);
  return index < kPipeMaxViewports ? index : 0u;
}

}  // namespace

void GeometryStage::transform_by_viewport_index(const DrawInput& draw, const RasterState& state,
                                                const ClipTestSettings& clip) {
  const uint32_t count = 1 + static_cast<uint32_t>(state.extra_viewports.size());
  viewport_transforms_.resize(count);
  draw_regions_.resize(count);
  for (uint32_t i = 0; i < count; ++i) {
    const Viewport& v = i == 0 ? state.viewport : state.extra_viewports[i - 1];
    viewport_transforms_[i] = make_viewport_transform(v, state.depth_zero_to_one);
    draw_regions_[i] = compute_draw_region(state, viewport_transforms_[i], i);
  }
  viewport_index_word_ = draw.layout.viewport_index_word();
  depth_zero_to_one_ = state.depth_zero_to_one;
  current_viewport_ = 0;
  for (uint32_t k = 0; k < draw.vertex_count; ++k) {
    const float* v = draw.vertices + size_t(k) * stride_;
    uint32_t index = clamp_viewport_index(v, viewport_index_word_);
    if (index >= count) {
      if (deferred_status_.ok())
        deferred_status_ = Status::error(StatusCode::unsupported,
                                         "a gl_ViewportIndex from viewportCount to 15 (undefined state)");
      index = 0;
    }
    transformed_[k] = transform_vertex_in_c(v, viewport_transforms_[index], clip);
  }
}

// Before each primitive of a draw with gl_ViewportIndex: its provoking vertex's viewport
// for clipping (new vertices' window coordinates) and its draw region for setup.
void GeometryStage::select_viewport(uint32_t provoking_slot) {
  if (viewport_index_word_ == 0) return;
  uint32_t index = clamp_viewport_index(vertices_ + size_t(provoking_slot) * stride_, viewport_index_word_);
  if (index >= viewport_transforms_.size()) index = 0;  // already reported by transform_by_viewport_index
  if (index == current_viewport_) return;
  current_viewport_ = index;
  ctx_.draw_region = draw_regions_[index];
  clipper_.set_viewport(viewport_transforms_[index]);
}

template <typename Fetch>
void GeometryStage::run_assembly(const DrawInput& draw, const Fetch& fetch) {
  const uint32_t length = assembly_length(draw);
  switch (vertices_per_primitive(draw.topology)) {
    case 1:
      assemble_points(length, fetch, [this](uint32_t id, uint32_t a) { process_point(id, a); });
      break;
    case 2:
      assemble_lines(draw.topology, length, fetch,
                     [this](uint32_t id, uint32_t a, uint32_t b, bool first) { process_line(id, a, b, first); });
      break;
    default:
      assemble_triangles(
          draw.topology, length, fetch,
          [this](uint32_t id, uint32_t a, uint32_t b, uint32_t c) { process_triangle(id, a, b, c); },
          provoking_last_);
      break;
  }
}

SetupVertex GeometryStage::vertex(uint32_t slot) const {
  return SetupVertex{transformed_[slot].window,
                     vertices_ + size_t(slot) * stride_ + varyings_offset_, slot};
}

// draw_pipe_user_cull.c: culled when, for some cull distance, every vertex is outside.
bool GeometryStage::cull_distance_rejects(const uint32_t* slots, uint32_t count) const {
  for (uint32_t j = 0; j < cull_count_; ++j) {
    bool all_out = true;
    for (uint32_t k = 0; k < count; ++k)
      all_out &= cull_distance_out(vertices_[size_t(slots[k]) * stride_ + cull_offset_ + j]);
    if (all_out) return true;
  }
  return false;
}

namespace {

// draw_pipe_cull.c cull_tri(): float determinant of the window positions (negative:
// counter-clockwise).
float window_determinant(const float* w0, const float* w1, const float* w2) {
  const float ex = w0[0] - w2[0];
  const float ey = w0[1] - w2[1];
  const float fx = w1[0] - w2[0];
  const float fy = w1[1] - w2[1];
  return ex * fy - ey * fx;
}

}  // namespace

bool GeometryStage::draw_module_culls(const float* w0, const float* w1, const float* w2) const {
  const float det = window_determinant(w0, w1, w2);
  const uint32_t cull = face_bits(draw_cull_mode_);
  if (det != 0) {
    const bool ccw = det < 0;
    const uint32_t face = ccw == front_ccw_ ? 1u : 2u;
    return (face & cull) != 0;
  }
  return (cull & 2u) != 0;  // zero area counts as back facing here
}

void GeometryStage::process_triangle(uint32_t prim_id, uint32_t a, uint32_t b, uint32_t c) {
  select_viewport(provoking_last_ ? c : a);
  if (polygon_mode_ != PolygonMode::fill) {
    process_unfilled_triangle(prim_id, a, b, c);
    return;
  }
  ++counters_.input_primitives;
  if (cull_count_) {
    const uint32_t slots[3] = {a, b, c};
    if (cull_distance_rejects(slots, 3)) {
      ++counters_.culled_cull_distance;
      return;
    }
  }
  const TransformedVertex& ta = transformed_[a];
  const TransformedVertex& tb = transformed_[b];
  const TransformedVertex& tc = transformed_[c];
  const uint32_t mask = ta.clipmask | tb.clipmask | tc.clipmask;
  if (mask) {
    process_clipped_triangle(prim_id, a, b, c, mask);
    return;
  }
  if (pipeline_for_all_ && draw_cull_mode_ != CullMode::none &&
      draw_module_culls(ta.window, tb.window, tc.window)) {
    ++counters_.culled_draw_cull;
    return;
  }
  const SetupVertex v0 = vertex(a), v1 = vertex(b), v2 = vertex(c);
  setup_triangle(prim_id, v0, v1, v2, nullptr);
}

void GeometryStage::process_clipped_triangle(uint32_t prim_id, uint32_t a, uint32_t b, uint32_t c,
                                             uint32_t mask) {
  const TransformedVertex& ta = transformed_[a];
  const TransformedVertex& tb = transformed_[b];
  const TransformedVertex& tc = transformed_[c];
  if (ta.clipmask & tb.clipmask & tc.clipmask) {
    ++counters_.culled_clip;
    return;
  }
  ++counters_.clipped;
  clipper_.load_vertex(loaded_[0], vertices_ + size_t(a) * stride_, ta, a);
  clipper_.load_vertex(loaded_[1], vertices_ + size_t(b) * stride_, tb, b);
  clipper_.load_vertex(loaded_[2], vertices_ + size_t(c) * stride_, tc, c);
  const ClipVertex* polygon[Clipper::kMaxPolygonVertices];
  const uint32_t n = clipper_.clip_triangle(&loaded_[0], &loaded_[1], &loaded_[2], mask, polygon);
  if (n < 3) {
    ++counters_.culled_clip;
    return;
  }
  // emit_poly(): the fan (p0, p[i-1], p[i]), flat attributes from the original v0; with
  // the last vertex provoking (p[i-1], p[i], p0), flat attributes from the original v2.
  const float* flat = provoking_last_ ? loaded_[2].varyings() : loaded_[0].varyings();
  for (uint32_t i = 2; i < n; ++i) {
    const ClipVertex* p0 = provoking_last_ ? polygon[i - 1] : polygon[0];
    const ClipVertex* p1 = provoking_last_ ? polygon[i] : polygon[i - 1];
    const ClipVertex* p2 = provoking_last_ ? polygon[0] : polygon[i];
    if (draw_cull_mode_ != CullMode::none &&
        draw_module_culls(p0->window(), p1->window(), p2->window())) {
      ++counters_.culled_draw_cull;
      continue;
    }
    const SetupVertex v0{p0->window(), p0->varyings(), p0->id};
    const SetupVertex v1{p1->window(), p1->varyings(), p1->id};
    const SetupVertex v2{p2->window(), p2->varyings(), p2->id};
    setup_triangle(prim_id, v0, v1, v2, flat);
  }
}

void GeometryStage::setup_triangle(uint32_t prim_id, const SetupVertex& v0, const SetupVertex& v1,
                                   const SetupVertex& v2, const float* flat_override) {
  PreparedPrimitive p;
  switch (prepare_triangle(ctx_, v0, v1, v2, &p)) {
    case SetupOutcome::drawn:
      break;
    case SetupOutcome::culled_zero_area:
      ++counters_.culled_zero_area;
      return;
    case SetupOutcome::culled_facing:
      ++counters_.culled_facing;
      return;
    case SetupOutcome::culled_outside:
      ++counters_.culled_outside;
      return;
  }
  if (flat_override) p.flat_source = flat_override;
  emit(prim_id, p);
}

// clip_point_guard_xy's test for a vertex it does not clip in x/y: w > 0 and finite x, y.
bool GeometryStage::all_finite_in_front(uint32_t slot) const {
  const float* clip = vertices_ + size_t(slot) * stride_;
  return clip[3] > 0.0f && std::isfinite(clip[0]) && std::isfinite(clip[1]);
}

void GeometryStage::process_unfilled_triangle(uint32_t prim_id, uint32_t a, uint32_t b, uint32_t c) {
  ++counters_.input_primitives;
  const uint32_t slots[3] = {a, b, c};
  if (cull_count_ && cull_distance_rejects(slots, 3)) {
    ++counters_.culled_cull_distance;
    return;
  }
  const TransformedVertex* t[3] = {&transformed_[a], &transformed_[b], &transformed_[c]};
  if (t[0]->clipmask & t[1]->clipmask & t[2]->clipmask) {
    ++counters_.culled_clip;
    return;
  }
  const float point_sizes[3] = {vertices_[size_t(a) * stride_ + rec::kVertexWordPointSize],
                                vertices_[size_t(b) * stride_ + rec::kVertexWordPointSize],
                                vertices_[size_t(c) * stride_ + rec::kVertexWordPointSize]};
  const uint32_t outside = t[0]->clipmask | t[1]->clipmask | t[2]->clipmask;
  // Polygon mode POINT: lavapipe clips such a triangle against every plane but the four
  // x/y ones, as it clips a point list (clip_point_guard_xy), so a vertex outside the
  // viewport stays an ordinary vertex (setup culls it, or draws the part of a wide point
  // that overlaps) and no vertex is made on an x/y plane (measured; the triangle is still
  // culled when all its vertices are outside one plane, x/y included).
  const uint32_t clip_planes = polygon_mode_ == PolygonMode::point ? outside & ~kClipXyMask : outside;
  if (clip_planes) {
    process_clipped_unfilled_triangle(prim_id, a, b, c, clip_planes, point_sizes);
    return;
  }
  if (outside && !(all_finite_in_front(a) && all_finite_in_front(b) && all_finite_in_front(c))) {
    // Outside only x/y planes but behind the eye or not finite: lavapipe's setup would get
    // such a position unclipped, which is not reproduced.
    if (deferred_status_.ok())
      deferred_status_ = Status::error(StatusCode::unsupported,
                                       "polygon mode point on a vertex with w <= 0 or a non-finite position");
    return;
  }
  const SetupVertex v[3] = {vertex(a), vertex(b), vertex(c)};
  if (draw_cull_mode_ != CullMode::none && draw_module_culls(v[0].window, v[1].window, v[2].window)) {
    ++counters_.culled_draw_cull;
    return;
  }
  const float det = window_determinant(v[0].window, v[1].window, v[2].window);
  // The flatshade stage gives every vertex the provoking vertex's flat attributes.
  emit_unfilled(prim_id, v, point_sizes, det, 7u, provoking_last_ ? v[2].varyings : v[0].varyings);
}

// The draw module's order for an unfilled triangle that needs clipping: the clipper's
// polygon as a fan (emit_poly), the float-determinant cull of each fan triangle, then the
// unfilled stage drawing the edges (or vertices) whose header flag and vertex flag are
// both set. With the first vertex provoking, fan triangle i = (p0, p[i-1], p[i]) has
// FLAG_0 (edge p0-p1) only when i == 2, FLAG_1 (edge p[i-1]-p[i]) from edges[i-1], and
// FLAG_2 (edge p[i]-p0) only for the last one, from edges[n-1]; flat attributes come
// from the original first vertex. With the last vertex provoking the fan triangle is
// (p[i-1], p[i], p0): the same edges under FLAG_2, FLAG_0 and FLAG_1, flat attributes
// from the original last vertex. `mask` holds the planes to clip against. Points keep
// their vertices' sizes; one the clipper makes gets the size interpolated between two
// vertices, which is reproduced only when all three sizes are equal.
void GeometryStage::process_clipped_unfilled_triangle(uint32_t prim_id, uint32_t a, uint32_t b, uint32_t c,
                                                      uint32_t mask, const float point_sizes[3]) {
  ++counters_.clipped;
  clipper_.load_vertex(loaded_[0], vertices_ + size_t(a) * stride_, transformed_[a], a);
  clipper_.load_vertex(loaded_[1], vertices_ + size_t(b) * stride_, transformed_[b], b);
  clipper_.load_vertex(loaded_[2], vertices_ + size_t(c) * stride_, transformed_[c], c);
  const ClipVertex* polygon[Clipper::kMaxPolygonVertices];
  bool edges[Clipper::kMaxPolygonVertices];
  const uint32_t n = clipper_.clip_triangle(&loaded_[0], &loaded_[1], &loaded_[2], mask, polygon, edges);
  if (n < 3) {
    ++counters_.culled_clip;
    return;
  }
  const bool one_size = point_sizes[0] == point_sizes[1] && point_sizes[1] == point_sizes[2];
  // emit_poly (the version whose intersections interpolate from the closer vertex, as
  // the clipper here: it emits null fan triangles too, older ones skipped them).
  const uint32_t edge_first = provoking_last_ ? 4u : 1u;
  const uint32_t edge_middle = provoking_last_ ? 1u : 2u;
  const uint32_t edge_last = provoking_last_ ? 2u : 4u;
  const float* flat = provoking_last_ ? loaded_[2].varyings() : loaded_[0].varyings();
  uint32_t header = (edges[0] ? edge_first : 0u) | edge_middle;
  for (uint32_t i = 2; i < n; ++i, header = edge_middle) {
    const ClipVertex* p[3] = {polygon[0], polygon[i - 1], polygon[i]};
    if (provoking_last_) {
      p[0] = polygon[i - 1];
      p[1] = polygon[i];
      p[2] = polygon[0];
    }
    if (!edges[i - 1]) header &= ~edge_middle;
    if (i == n - 1 && edges[n - 1]) header |= edge_last;
    if (draw_cull_mode_ != CullMode::none && draw_module_culls(p[0]->window(), p[1]->window(), p[2]->window())) {
      ++counters_.culled_draw_cull;
      continue;
    }
    uint32_t edge_mask = 0;
    for (uint32_t k = 0; k < 3; ++k)
      if ((header & (1u << k)) && p[k]->edge) edge_mask |= 1u << k;
    const SetupVertex v[3] = {{p[0]->window(), p[0]->varyings(), p[0]->id},
                              {p[1]->window(), p[1]->varyings(), p[1]->id},
                              {p[2]->window(), p[2]->varyings(), p[2]->id}};
    float sizes[3] = {point_sizes[0], point_sizes[0], point_sizes[0]};
    if (polygon_mode_ == PolygonMode::point) {
      for (uint32_t k = 0; k < 3; ++k) {
        uint32_t original = 0;
        while (original < 3 && p[k] != &loaded_[original]) ++original;
        if (original < 3) {
          sizes[k] = point_sizes[original];
        } else if ((edge_mask & (1u << k)) && !one_size) {
          if (deferred_status_.ok())
            deferred_status_ = Status::error(StatusCode::unsupported,
                                             "polygon mode point on a clipped triangle with differing point sizes");
          return;
        }
      }
    }
    const float det = window_determinant(v[0].window, v[1].window, v[2].window);
    emit_unfilled(prim_id, v, sizes, det, edge_mask, flat);
  }
}

// A triangle that survived the draw module's cull (`det` its float determinant) through
// the offset stage (with depth bias: the triangle's offset added to its vertices' z,
// unfilled_offset.h), then draw_pipe_unfilled.c lines() / points(): the edges v2-v0,
// v0-v1, v1-v2, or the vertices v0, v1, v2, in that order, those whose bit is in
// `edge_mask` (bit k: edge vk-v(k+1) or vertex vk; all of them without clipping), with the
// triangle's flat attributes (the flatshade stage runs first) and primitive id.
void GeometryStage::emit_unfilled(uint32_t prim_id, const SetupVertex* v, const float point_sizes[3], float det,
                                  uint32_t edge_mask, const float* flat_source) {
  const bool front = front_ccw_ ? det < 0.0f : det > 0.0f;
  const bool front_facing = unfilled_keeps_facing_ ? front : true;
  // The offset stage works on copies of the vertices: a vertex shared with the next fan
  // triangle or the next triangle of a strip keeps its own z there.
  float offset_windows[3][4];
  SetupVertex offset_vertices[3];
  if (offset_unfilled_) {
    const float z_offset = unfilled_triangle_depth_offset(ctx_, v[0].window, v[1].window, v[2].window, det);
    for (int k = 0; k < 3; ++k) {
      offset_window_position(v[k].window, z_offset, offset_windows[k]);
      offset_vertices[k] = SetupVertex{offset_windows[k], v[k].varyings, v[k].id};
    }
    v = offset_vertices;
  }
  for (int k = 0; k < 3; ++k) {
    const int first = polygon_mode_ == PolygonMode::line ? (k + 2) % 3 : k;
    if ((edge_mask & (1u << first)) == 0) continue;
    PreparedPrimitive p;
    const SetupOutcome outcome = polygon_mode_ == PolygonMode::line
                                     ? prepare_line(ctx_, v[first], v[(first + 1) % 3], &p)
                                     : prepare_point(ctx_, v[first], point_sizes[first], &p);
    if (outcome == SetupOutcome::culled_zero_area) {
      ++counters_.culled_zero_area;
      continue;
    }
    if (outcome != SetupOutcome::drawn) {
      ++counters_.culled_outside;
      continue;
    }
    p.flat_source = flat_source;
    p.front_facing = front_facing;
    emit(prim_id, p);
  }
}

void GeometryStage::process_line(uint32_t prim_id, uint32_t a, uint32_t b, bool first_of_strip) {
  if (first_of_strip) stipple_counter_ = 0;
  select_viewport(provoking_last_ ? b : a);
  ++counters_.input_primitives;
  if (cull_count_) {
    const uint32_t slots[2] = {a, b};
    if (cull_distance_rejects(slots, 2)) {
      ++counters_.culled_cull_distance;
      return;
    }
  }
  const uint32_t m0 = transformed_[a].clipmask, m1 = transformed_[b].clipmask;
  SetupVertex v0, v1;
  const float* flat_override = nullptr;
  if (m0 | m1) {
    if (m0 & m1) {
      ++counters_.culled_clip;
      return;
    }
    ++counters_.clipped;
    clipper_.load_vertex(loaded_[0], vertices_ + size_t(a) * stride_, transformed_[a], a);
    clipper_.load_vertex(loaded_[1], vertices_ + size_t(b) * stride_, transformed_[b], b);
    const ClipVertex* ends[2];
    if (!clipper_.clip_line(&loaded_[0], m0, &loaded_[1], m1, ends)) {
      ++counters_.culled_clip;
      return;
    }
    v0 = SetupVertex{ends[0]->window(), ends[0]->varyings(), ends[0]->id};
    v1 = SetupVertex{ends[1]->window(), ends[1]->varyings(), ends[1]->id};
    flat_override = loaded_[provoking_last_ ? 1 : 0].varyings();  // do_clip_line's copy_flat
  } else {
    v0 = vertex(a);
    v1 = vertex(b);
  }
  if (stipple_) {
    emit_stippled_line(prim_id, v0, v1);
    return;
  }
  emit_line(prim_id, v0, v1, flat_override);
}

void GeometryStage::emit_line(uint32_t prim_id, const SetupVertex& v0, const SetupVertex& v1,
                              const float* flat_override) {
  PreparedPrimitive p;
  switch (prepare_line(ctx_, v0, v1, &p)) {
    case SetupOutcome::drawn:
      break;
    case SetupOutcome::culled_zero_area:
      ++counters_.culled_zero_area;
      return;
    default:
      ++counters_.culled_outside;
      return;
  }
  if (flat_override) p.flat_source = flat_override;
  emit(prim_id, p);
}

// draw_pipe_stipple.c: the line walked one pixel of its length (Euclidean for rectangular
// lines, the major axis for Bresenham ones) at a time, pixel i
// on when bit ((counter + i) / factor) & 15 of the pattern is; each run of on pixels
// becomes a line between the points at t = start / length and end / length (or the
// line's own end), every attribute interpolated linearly in screen space (its window
// position, 1/w included, and its outputs); the counter goes on by ceil(length) along a
// strip.
void GeometryStage::emit_stippled_line(uint32_t prim_id, const SetupVertex& v0, const SetupVertex& v1) {
  const float* p0 = v0.window;
  const float* p1 = v1.window;
  float length;
  if (ctx_.rectangular_lines) {
    const float dx = p1[0] - p0[0];
    const float dy = p1[1] - p0[1];
    length = std::sqrt(dx * dx + dy * dy);
  } else {
    const float dx = p0[0] > p1[0] ? p0[0] - p1[0] : p1[0] - p0[0];
    const float dy = p0[1] > p1[1] ? p0[1] - p1[1] : p1[1] - p0[1];
    length = dx > dy ? dx : dy;  // MAX2
  }
  const int32_t whole = std::isfinite(length) ? int32_t(std::ceil(length)) : 0;
  const uint32_t words = 4u * ctx_.varying_count;
  auto interpolate = [&](float t, float* window, float* varyings) {
    for (int k = 0; k < 4; ++k) window[k] = p0[k] + t * (p1[k] - p0[k]);
    for (uint32_t k = 0; k < words; ++k) varyings[k] = v0.varyings[k] + t * (v1.varyings[k] - v0.varyings[k]);
  };
  auto segment = [&](float t0, float t1) {
    float w0[4], w1[4];
    SetupVertex a = v0, b = v1;
    if (t0 > 0.0f) {
      interpolate(t0, w0, stipple_varyings_[0].data());
      a = SetupVertex{w0, stipple_varyings_[0].data(), v0.id};
    }
    if (t1 < 1.0f) {
      interpolate(t1, w1, stipple_varyings_[1].data());
      b = SetupVertex{w1, stipple_varyings_[1].data(), v1.id};
    }
    emit_line(prim_id, a, b, nullptr);
  };
  for (auto& v : stipple_varyings_) v.resize(words);
  float start = 0;
  bool on = false;
  for (int32_t i = 0; i < whole; ++i) {
    const uint32_t bit = ((stipple_counter_ + uint32_t(i)) / stipple_factor_) & 15u;
    const bool result = ((1u << bit) & stipple_pattern_) != 0;
    if (result == on) continue;
    if (on)
      segment(start / length, float(i) / length);
    else
      start = float(i);
    on = result;
  }
  if (on && start < length) segment(start / length, 1.0f);
  stipple_counter_ += uint32_t(whole);
}

void GeometryStage::process_point(uint32_t prim_id, uint32_t a) {
  select_viewport(a);
  ++counters_.input_primitives;
  if (cull_count_ && cull_distance_rejects(&a, 1)) {
    ++counters_.culled_cull_distance;
    return;
  }
  const float* vertex_data = vertices_ + size_t(a) * stride_;
  if (!Clipper::point_survives(vertex_data, transformed_[a].clipmask)) {
    ++counters_.culled_clip;
    return;
  }
  const SetupVertex v = vertex(a);
  PreparedPrimitive p;
  if (prepare_point(ctx_, v, vertex_data[rec::kVertexWordPointSize], &p) != SetupOutcome::drawn) {
    ++counters_.culled_outside;
    return;
  }
  emit(prim_id, p);
}

void GeometryStage::write_setup(const PreparedPrimitive& p, uint32_t* packet) const {
  switch (p.kind) {
    case rec::kPrimKindTriangle:
      write_triangle_setup(ctx_, p, packet);
      break;
    case rec::kPrimKindLine:
      write_line_setup(ctx_, p, packet);
      break;
    default:
      write_point_setup(ctx_, p, packet);
      break;
  }
}

void GeometryStage::emit(uint32_t prim_id, PreparedPrimitive& p) {
  ++counters_.setup_primitives;
  const uint32_t bound = fragment_bound(p.twice_area_fixed, p.extent_fixed);
  const uint32_t words = rec::pom_prim_packet_words(p.kind, ctx_.varying_count);
  const uint32_t header = rec::pom_make_header(
      rec::kRecordPrimitive, words, p.kind | (p.front_facing ? rec::kPrimFlagFrontFacing : 0u));
  constexpr uint32_t none = distribution::Distributor::kNoVertex;
  const uint32_t id0 = p.v[0]->id;
  const uint32_t id1 = p.kind != rec::kPrimKindPoint ? p.v[1]->id : none;
  const uint32_t id2 = p.kind == rec::kPrimKindTriangle ? p.v[2]->id : none;
  auto fill_fixed = [&](uint32_t* packet, const PixelRect& piece) {
    packet[rec::kPrimWordHeader] = header;
    packet[rec::kPrimWordPrimitiveId] = prim_id;
    packet[rec::kPrimWordBoxMin] = rec::pom_pack_xy(uint32_t(piece.x0), uint32_t(piece.y0));
    packet[rec::kPrimWordBoxMax] = rec::pom_pack_xy(uint32_t(piece.x1), uint32_t(piece.y1));
  };

  const int32_t stamp = int32_t(config_.stamp_size);
  const bool one_stamp = p.box.x1 - (p.box.x0 & ~1) < stamp && p.box.y1 - (p.box.y0 & ~1) < stamp;
  if (one_stamp) {
    // The common case: one piece, and (Pomegranate) one destination; the setup is
    // written straight into the stream.
    distribution::PrimitiveSummary summary;
    summary.kind = p.kind;
    summary.estimated_fragments = piece_fragment_estimate(p.box, bound);
    summary.box = p.box;
    uint64_t mask = out_->route(summary);
    if ((mask & (mask - 1)) == 0 && mask) {
      const uint32_t r = static_cast<uint32_t>(__builtin_ctzll(mask));
      uint32_t* packet = out_->emit_primitive(r, words, summary.estimated_fragments, id0, id1, id2);
      ++counters_.pieces;
      fill_fixed(packet, p.box);
      write_setup(p, packet);
      return;
    }
    // Several destinations (a broadcasting policy): same as the pieces below.
    write_setup(p, scratch_packet_.data());
    while (mask) {
      const uint32_t r = static_cast<uint32_t>(__builtin_ctzll(mask));
      mask &= mask - 1;
      uint32_t* packet = out_->emit_primitive(r, words, summary.estimated_fragments, id0, id1, id2);
      ++counters_.pieces;
      fill_fixed(packet, p.box);
      std::memcpy(packet + rec::kPrimWordPlanes, scratch_packet_.data() + rec::kPrimWordPlanes,
                  (words - rec::kPrimWordPlanes) * sizeof(uint32_t));
    }
    return;
  }

  // Subdivided: the same setup for every stamp, computed once and copied.
  const StampGrid grid = make_stamp_grid(p.box, config_.stamp_size);
  ++counters_.subdivided;
  write_setup(p, scratch_packet_.data());
  for (uint32_t i = 0; i < grid.count(); ++i) {
    const PixelRect piece = grid.piece(i);
    distribution::PrimitiveSummary summary;
    summary.kind = p.kind;
    summary.estimated_fragments = piece_fragment_estimate(piece, bound);
    summary.box = piece;
    uint64_t mask = out_->route(summary);
    while (mask) {
      const uint32_t r = static_cast<uint32_t>(__builtin_ctzll(mask));
      mask &= mask - 1;
      uint32_t* packet = out_->emit_primitive(r, words, summary.estimated_fragments, id0, id1, id2);
      ++counters_.pieces;
      fill_fixed(packet, piece);
      std::memcpy(packet + rec::kPrimWordPlanes, scratch_packet_.data() + rec::kPrimWordPlanes,
                  (words - rec::kPrimWordPlanes) * sizeof(uint32_t));
    }
  }
}

}  // namespace pom::geometry
