// Port of lavapipe's clipper (Mesa 22.3.6 src/gallium/auxiliary/draw/draw_pipe_clip.c:
// interp(), do_clip_tri(), do_clip_line(), clip_point_guard_xy()); see clipper.h.
// Compiled with -ffp-contract=off: this code is C in Mesa, built for baseline x86-64, so
// none of its multiply-adds is fused.
#include "geometry/clipper.h"

#include <cmath>
#include <cstring>

namespace pom::geometry {

namespace {

inline bool is_inf_or_nan(float v) { return !std::isfinite(v); }

// dot4() of draw_pipe_clip.c, evaluated left to right.
inline float dot4(const float* a, const float* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

// LINTERP(T, OUT, IN) = OUT + T * (IN - OUT)
inline void interp_attr(float* dst, float t, const float* in, const float* out) {
  dst[0] = out[0] + t * (in[0] - out[0]);
  dst[1] = out[1] + t * (in[1] - out[1]);
  dst[2] = out[2] + t * (in[2] - out[2]);
  dst[3] = out[3] + t * (in[3] - out[3]);
}

inline void set4(float* p, float a, float b, float c, float d) {
  p[0] = a;
  p[1] = b;
  p[2] = c;
  p[3] = d;
}

}  // namespace

void Clipper::configure(const records::VertexLayout& layout, const ViewportTransform& viewport,
                        bool depth_zero_to_one) {
  // draw_context.c plane table; draw_pt_post_vs.c replaces the near plane for [0, 1] depth.
  set4(planes_[0], -1, 0, 0, 1);
  set4(planes_[1], 1, 0, 0, 1);
  set4(planes_[2], 0, -1, 0, 1);
  set4(planes_[3], 0, 1, 0, 1);
  if (depth_zero_to_one)
    set4(planes_[4], 0, 0, 1, 0);
  else
    set4(planes_[4], 0, 0, 1, 1);
  set4(planes_[5], 0, 0, -1, 1);
  viewport_ = viewport;
  varying_count_ = layout.varying_count;
  varyings_offset_ = layout.varyings_offset();
  distance_count_ = layout.clip_count + layout.cull_count;
  any_noperspective_ = false;
  for (uint32_t i = 0; i < varying_count_; ++i) {
    interp_[i] = layout.interpolation[i];
    any_noperspective_ |= interp_[i] == records::kInterpNoPerspective;
  }
}

void Clipper::load_vertex(ClipVertex& dst, const float* vertex,
                          const TransformedVertex& transformed, uint32_t id) const {
  std::memcpy(dst.data, vertex, 4 * sizeof(float));
  std::memcpy(dst.data + 4, transformed.window, 4 * sizeof(float));
  std::memset(dst.data + 8, 0, 8 * sizeof(float));
  std::memcpy(dst.data + 8, vertex + records::kVertexWordDistances,
              distance_count_ * sizeof(float));
  std::memcpy(dst.data + 16, vertex + varyings_offset_, 4 * varying_count_ * sizeof(float));
  dst.id = id;
  dst.edge = true;
}

float Clipper::plane_distance(const ClipVertex& v, uint32_t plane_index) const {
  if (plane_index < kClipFrustumPlanes) return dot4(v.clip(), planes_[plane_index]);
  return v.distances()[plane_index - kClipFrustumPlanes];
}

ClipVertex* Clipper::new_vertex() {
  ClipVertex* v = &scratch_[scratch_used_++];
  v->id = next_id_++;
  if (next_id_ == 0xffffffffu) next_id_ = kFirstNewVertexId;  // 0xffffffff means no vertex
  return v;
}

// interp(): dst = out + t * (in - out) for clip position and attributes; the new window
// position is computed in C, not fused.
void Clipper::interpolate(ClipVertex& dst, float t, const ClipVertex& out,
                          const ClipVertex& in) const {
  interp_attr(dst.data, t, in.data, out.data);
  const float* pos = dst.data;
  const float oow = 1.0f / pos[3];
  dst.data[4] = pos[0] * oow * viewport_.scale[0] + viewport_.translate[0];
  dst.data[5] = pos[1] * oow * viewport_.scale[1] + viewport_.translate[1];
  dst.data[6] = pos[2] * oow * viewport_.scale[2] + viewport_.translate[2];
  dst.data[7] = oow;

  // Distances and smooth varyings are "perspective" attributes for the clipper.
  interp_attr(dst.data + 8, t, in.data + 8, out.data + 8);
  interp_attr(dst.data + 12, t, in.data + 12, out.data + 12);
  float t_nopersp = t;
  if (any_noperspective_) {
    // Screen-space t from x (or y when x is equal); falls back to t.
    for (int k = 0; k < 2; ++k) {
      if (in.data[k] != out.data[k]) {
        const float in_coord = in.data[k] / in.data[3];
        const float out_coord = out.data[k] / out.data[3];
        const float dst_coord = dst.data[k] / dst.data[3];
        t_nopersp = (dst_coord - out_coord) / (in_coord - out_coord);
        break;
      }
    }
  }
  for (uint32_t i = 0; i < varying_count_; ++i) {
    float* d = dst.data + 16 + 4 * i;
    const float* a = in.data + 16 + 4 * i;
    const float* b = out.data + 16 + 4 * i;
    switch (interp_[i]) {
      case records::kInterpSmooth:
        interp_attr(d, t, a, b);
        break;
      case records::kInterpNoPerspective:
        interp_attr(d, t_nopersp, a, b);
        break;
      default:  // flat: taken from the provoking vertex by setup, never interpolated
        set4(d, 0, 0, 0, 0);
        break;
    }
  }
}

uint32_t Clipper::clip_triangle(const ClipVertex* v0, const ClipVertex* v1, const ClipVertex* v2,
                                uint32_t clipmask, const ClipVertex** polygon, bool* edges) {
  const ClipVertex* a[kMaxPolygonVertices];
  const ClipVertex* b[kMaxPolygonVertices];
  const ClipVertex** inlist = a;
  const ClipVertex** outlist = b;
  bool a_edges[kMaxPolygonVertices + 1], b_edges[kMaxPolygonVertices + 1];
  bool* in_edges = a_edges;
  bool* out_edges = b_edges;
  uint32_t n = 3;
  scratch_used_ = 0;
  inlist[0] = v0;
  inlist[1] = v1;
  inlist[2] = v2;
  in_edges[0] = in_edges[1] = in_edges[2] = true;  // DRAW_PIPE_EDGE_FLAG_ALL

  while (clipmask && n >= 3) {
    const uint32_t plane = static_cast<uint32_t>(__builtin_ctz(clipmask));
    clipmask &= ~(1u << plane);
    const bool user_plane = plane >= kClipFrustumPlanes;
    const ClipVertex* vert_prev = inlist[0];
    bool edge_prev = in_edges[0];
    float dp_prev = plane_distance(*vert_prev, plane);
    if (is_inf_or_nan(dp_prev)) return 0;  // discard nan
    if (n >= kMaxPolygonVertices) return 0;
    inlist[n] = inlist[0];  // prevent rotation of vertices
    in_edges[n] = in_edges[0];
    uint32_t outcount = 0;

    for (uint32_t i = 1; i <= n; ++i) {
      const ClipVertex* vert = inlist[i];
      const bool edge = in_edges[i];
      const float dp = plane_distance(*vert, plane);
      if (is_inf_or_nan(dp)) return 0;
      bool different_sign;
      if (dp_prev >= 0.0f) {
        if (outcount >= kMaxPolygonVertices) return 0;
        out_edges[outcount] = edge_prev;
        outlist[outcount++] = vert_prev;
        different_sign = dp < 0.0f;
      } else {
        different_sign = !(dp < 0.0f);
      }
      if (different_sign) {
        if (scratch_used_ >= kMaxPolygonVertices + 1) return 0;
        if (outcount >= kMaxPolygonVertices) return 0;
        ClipVertex* nv = new_vertex();
        // Edge flags: going out, the new vertex starts the edge along the plane, drawn
        // only for a user plane (the draw module copies NVIDIA here); coming back in, it
        // continues the edge it cuts.
        if (dp < 0.0f) {
          out_edges[outcount] = user_plane ? true : edge_prev;
          nv->edge = user_plane;
        } else {
          out_edges[outcount] = edge_prev;
          nv->edge = vert_prev->edge;
        }
        outlist[outcount++] = nv;
        const float denom = dp - dp_prev;
        if (dp < 0.0f) {
          // Going out: interpolate from whichever end is closer to the plane.
          if (-dp < dp_prev) {
            interpolate(*nv, dp / denom, *vert, *vert_prev);
          } else {
            interpolate(*nv, -dp_prev / denom, *vert_prev, *vert);
          }
        } else {
          // Coming back in.
          if (-dp_prev < dp) {
            interpolate(*nv, -dp_prev / denom, *vert_prev, *vert);
          } else {
            interpolate(*nv, dp / denom, *vert, *vert_prev);
          }
        }
      }
      vert_prev = vert;
      edge_prev = edge;
      dp_prev = dp;
    }
    const ClipVertex** tmp = inlist;
    inlist = outlist;
    outlist = tmp;
    bool* tmp_edges = in_edges;
    in_edges = out_edges;
    out_edges = tmp_edges;
    n = outcount;
  }
  if (n < 3) return 0;
  for (uint32_t i = 0; i < n; ++i) polygon[i] = inlist[i];
  if (edges)
    for (uint32_t i = 0; i < n; ++i) edges[i] = in_edges[i];
  return n;
}

bool Clipper::clip_line(const ClipVertex* v0, uint32_t mask0, const ClipVertex* v1, uint32_t mask1,
                        const ClipVertex** out) {
  scratch_used_ = 0;
  uint32_t clipmask = mask0 | mask1;
  float t0 = 0.0f, t1 = 0.0f;
  while (clipmask) {
    const uint32_t plane = static_cast<uint32_t>(__builtin_ctz(clipmask));
    const float dp0 = plane_distance(*v0, plane);
    const float dp1 = plane_distance(*v1, plane);
    if (is_inf_or_nan(dp0) || is_inf_or_nan(dp1)) return false;
    if (dp1 < 0.0f) {
      const float t = dp1 / (dp1 - dp0);
      t1 = t1 > t ? t1 : t;  // MAX2
    }
    if (dp0 < 0.0f) {
      const float t = dp0 / (dp0 - dp1);
      t0 = t0 > t ? t0 : t;
    }
    if (t0 + t1 >= 1.0f) return false;
    clipmask &= ~(1u << plane);
  }
  out[0] = v0;
  out[1] = v1;
  if (mask0) {
    ClipVertex* nv = new_vertex();
    interpolate(*nv, t0, *v0, *v1);
    out[0] = nv;
  }
  if (mask1) {
    ClipVertex* nv = new_vertex();
    interpolate(*nv, t1, *v1, *v0);
    out[1] = nv;
  }
  return true;
}

bool Clipper::point_survives(const float* clip, uint32_t clipmask) {
  if (clipmask == 0) return true;
  if ((clipmask & ~0xfu) != 0) return false;  // outside z or a clip distance
  return !(clip[3] <= 0.0f || is_inf_or_nan(clip[0]) || is_inf_or_nan(clip[1]));
}

}  // namespace pom::geometry
