#include "codec/common/wavelet.h"

#include <cmath>
#include <string>

#include "codec/common/butterfly_stencil.h"

namespace semiwave {
namespace {

constexpr uint32_t kInvalid = 0xffffffffu;

// Halfedge adjacency of a level already known to be an oriented 2-manifold (the hierarchy
// validated the base): HalfedgeConnectivity's semantics (h = 3f + k, outgoing(v) = the
// boundary halfedge leaving v if any, else its lowest-index outgoing halfedge) without its
// hash map and checks: a per-vertex CSR of outgoing halfedges, twins found by scanning the
// other end's few outgoing halfedges. Linear time and memory.
class LevelAdjacency {
 public:
  LevelAdjacency(uint32_t vertex_count, const std::vector<Triangle>& triangles)
      : triangles_(triangles) {
    const auto hcount = static_cast<uint32_t>(triangles.size() * 3);
    start_.assign(size_t{vertex_count} + 1, 0);
    for (uint32_t h = 0; h < hcount; ++h) ++start_[from_vertex(h) + 1];
    for (uint32_t v = 0; v < vertex_count; ++v) start_[v + 1] += start_[v];
    halfedges_.resize(hcount);
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    for (uint32_t h = 0; h < hcount; ++h) halfedges_[fill[from_vertex(h)]++] = h;
    twin_.assign(hcount, kInvalid);
    for (uint32_t h = 0; h < hcount; ++h) twin_[h] = find(to_vertex(h), from_vertex(h));
    outgoing_.assign(vertex_count, kInvalid);
    for (uint32_t v = 0; v < vertex_count; ++v) {
      for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) {
        const uint32_t h = halfedges_[i];
        if (outgoing_[v] == kInvalid || twin_[h] == kInvalid) outgoing_[v] = h;
      }
    }
  }

  static uint32_t next(uint32_t h) { return h - h % 3 + (h % 3 + 1) % 3; }
  static uint32_t prev(uint32_t h) { return h - h % 3 + (h % 3 + 2) % 3; }
  uint32_t from_vertex(uint32_t h) const { return triangles_[h / 3][h % 3]; }
  uint32_t to_vertex(uint32_t h) const { return triangles_[h / 3][(h % 3 + 1) % 3]; }
  uint32_t twin(uint32_t h) const { return twin_[h]; }
  uint32_t outgoing(uint32_t v) const { return outgoing_[v]; }
  bool is_boundary_vertex(uint32_t v) const {
    return outgoing_[v] != kInvalid && twin_[outgoing_[v]] == kInvalid;
  }
  uint32_t rotate_ccw(uint32_t h) const { return twin_[prev(h)]; }
  // The halfedge a -> b, or kInvalid.
  uint32_t find(uint32_t a, uint32_t b) const {
    for (uint32_t i = start_[a]; i < start_[a + 1]; ++i)
      if (to_vertex(halfedges_[i]) == b) return halfedges_[i];
    return kInvalid;
  }

 private:
  const std::vector<Triangle>& triangles_;
  std::vector<uint32_t> start_, halfedges_, twin_, outgoing_;
};
using butterfly::kPi;

// Accumulates one new vertex's prediction stencil.
class StencilWriter {
 public:
  explicit StencilWriter(LevelStencil* s) : s_(s) {}
  void add(uint32_t v, double w) {
    s_->predict_vertices.push_back(v);
    s_->predict_weights.push_back(w);
  }
  void finish() {
    s_->predict_offsets.push_back(static_cast<uint32_t>(s_->predict_vertices.size()));
  }

 private:
  LevelStencil* s_;
};

// Halfedge of the coarse edge (a, b): a -> b if it exists, else b -> a; kInvalid if absent.
uint32_t find_halfedge(const LevelAdjacency& c, uint32_t a, uint32_t b) {
  const uint32_t h = c.find(a, b);
  return h != kInvalid ? h : c.find(b, a);
}

uint32_t opposite(const LevelAdjacency& c, uint32_t h) {
  return c.to_vertex(LevelAdjacency::next(h));
}

// Valence of an interior vertex from its outgoing halfedge h (rotation wraps around).
uint32_t interior_valence(const LevelAdjacency& c, uint32_t h) {
  uint32_t k = 0;
  uint32_t g = h;
  do {
    ++k;
    g = c.rotate_ccw(g);
  } while (g != h);
  return k;
}

// LevelAdjacency seen through butterfly_stencil.h's interface (same answers as before the
// stencil was shared: outgoing(v) is v's only outgoing boundary halfedge on a manifold).
struct ExplicitAdjacency {
  using Halfedge = uint32_t;
  const LevelAdjacency& c;
  static bool is_valid(uint32_t h) { return h != kInvalid; }
  uint32_t twin(uint32_t h) const { return c.twin(h); }
  static uint32_t next(uint32_t h) { return LevelAdjacency::next(h); }
  static uint32_t prev(uint32_t h) { return LevelAdjacency::prev(h); }
  uint32_t rotate_ccw(uint32_t h) const { return c.rotate_ccw(h); }
  uint32_t from_vertex(uint32_t h) const { return c.from_vertex(h); }
  uint32_t to_vertex(uint32_t h) const { return c.to_vertex(h); }
  bool is_boundary_from(uint32_t h) const { return c.is_boundary_vertex(c.from_vertex(h)); }
  uint32_t valence_from(uint32_t h) const { return interior_valence(c, h); }
  uint32_t boundary_out_of_start(uint32_t h) const { return c.outgoing(c.from_vertex(h)); }
  uint32_t boundary_out_of_end(uint32_t h) const { return c.outgoing(c.to_vertex(h)); }
};

// Loop's vertex rule lists (LevelStencil::vertex_weights) from the update lists, which hold
// every new vertex on an edge incident to e in increasing o; a new vertex is on a boundary
// edge iff its frame has no twin vertex.
void build_vertex_rule(LevelStencil* s) {
  s->vertex_weights.assign(s->coarse_count, 0.0);
  s->vertex_offsets.assign(size_t{s->coarse_count} + 1, 0);
  s->vertex_details.clear();
  s->vertex_details.reserve(s->update_details.size());
  for (uint32_t e = 0; e < s->coarse_count; ++e) {
    const uint32_t first = s->update_offsets[e], last = s->update_offsets[e + 1];
    uint32_t boundary = 0;
    for (uint32_t i = first; i < last; ++i)
      boundary += s->frame_vertices[s->update_details[i]][3] == LevelStencil::kNone;
    if (boundary == 0 && last > first) {
      s->vertex_weights[e] = loop_vertex_weight(last - first);
      s->vertex_details.insert(s->vertex_details.end(), s->update_details.begin() + first,
                               s->update_details.begin() + last);
    } else if (boundary == 2) {
      s->vertex_weights[e] = 0.25;
      for (uint32_t i = first; i < last; ++i) {
        const uint32_t o = s->update_details[i];
        if (s->frame_vertices[o][3] == LevelStencil::kNone) s->vertex_details.push_back(o);
      }
    }
    s->vertex_offsets[e + 1] = static_cast<uint32_t>(s->vertex_details.size());
  }
}

}  // namespace

const char* wavelet_transform_name(WaveletTransform transform) {
  switch (transform) {
    case WaveletTransform::kLinear:
      return "linear";
    case WaveletTransform::kLoop:
      return "loop";
    case WaveletTransform::kButterfly:
      return "butterfly";
    case WaveletTransform::kButterflyNormal:
      return "butterfly-normal";
    case WaveletTransform::kLoopCrease:
      return "loop-crease";
    case WaveletTransform::kButterflyNormalCrease:
      return "butterfly-normal-crease";
  }
  return "unknown";
}

bool has_crease_rules(WaveletTransform transform) {
  return transform == WaveletTransform::kLoopCrease ||
         transform == WaveletTransform::kButterflyNormalCrease;
}

const char* wavelet_update_name(WaveletUpdate update) {
  switch (update) {
    case WaveletUpdate::kNone:
      return "none";
    case WaveletUpdate::kEdgeEighth:
      return "edge-eighth";
    case WaveletUpdate::kLoopVertex:
      return "loop-vertex";
  }
  return "unknown";
}

bool is_valid_wavelet_pair(WaveletTransform transform, WaveletUpdate update) {
  if (static_cast<int>(transform) > static_cast<int>(kLastWaveletTransform) ||
      static_cast<int>(update) > static_cast<int>(WaveletUpdate::kLoopVertex)) {
    return false;
  }
  if (update == WaveletUpdate::kNone) return true;
  if (transform == WaveletTransform::kButterflyNormal || has_crease_rules(transform)) return false;
  return update != WaveletUpdate::kLoopVertex || transform == WaveletTransform::kLoop;
}

double loop_vertex_weight(uint32_t valence) {
  const double n = static_cast<double>(valence);
  const double t = 0.375 + 0.25 * std::cos(2.0 * kPi / n);
  return (8.0 * ((0.625 - t * t) / n)) / 5.0;
}

Result<LevelStencil> build_level_stencil(WaveletTransform transform,
                                         const SemiRegularHierarchy& hierarchy, int level,
                                         WaveletUpdate update) {
  if (level < 1 || level > hierarchy.levels()) {
    return Status(StatusCode::kInvalidArgument, "wavelet stencil: level " + std::to_string(level) +
                                                    " outside 1.." +
                                                    std::to_string(hierarchy.levels()));
  }
  if (static_cast<int>(transform) > static_cast<int>(kLastWaveletTransform)) {
    return Status(StatusCode::kInvalidArgument, "wavelet stencil: unknown transform " +
                                                    std::to_string(static_cast<int>(transform)));
  }
  if (!is_valid_wavelet_pair(transform, update)) {
    return Status(StatusCode::kInvalidArgument,
                  std::string("wavelet stencil: the ") + wavelet_transform_name(transform) +
                      " transform takes no " + wavelet_update_name(update) + " update");
  }
  LevelStencil s;
  s.transform = transform;
  s.level = level;
  s.coarse_count = hierarchy.vertex_count(level - 1);
  s.fine_count = hierarchy.vertex_count(level);
  const auto& parents = hierarchy.parents(level);
  const uint32_t count = s.new_count();
  const LevelAdjacency c(s.coarse_count, hierarchy.triangles(level - 1));

  s.predict_offsets.reserve(count + 1);
  s.predict_offsets.push_back(0);
  const bool butterfly = transform == WaveletTransform::kButterfly ||
                         transform == WaveletTransform::kButterflyNormal ||
                         transform == WaveletTransform::kButterflyNormalCrease;
  const size_t per_vertex = butterfly ? 10 : 4;
  s.predict_vertices.reserve(size_t{count} * per_vertex);
  s.predict_weights.reserve(size_t{count} * per_vertex);
  s.frame_vertices.resize(count);
  StencilWriter out(&s);
  for (uint32_t o = 0; o < count; ++o) {
    const auto [a, b] = parents[o];
    const uint32_t h = find_halfedge(c, a, b);
    if (h == kInvalid) {
      return Status(StatusCode::kInternal, "wavelet stencil: parent edge (" + std::to_string(a) +
                                               ", " + std::to_string(b) + ") not in level " +
                                               std::to_string(level - 1));
    }
    const uint32_t t = c.twin(h);
    s.frame_vertices[o] = {c.from_vertex(h), c.to_vertex(h), opposite(c, h),
                           t == kInvalid ? LevelStencil::kNone : opposite(c, t)};
    switch (transform) {
      case WaveletTransform::kLinear:
        out.add(a, 0.5);
        out.add(b, 0.5);
        break;
      case WaveletTransform::kLoop:
      case WaveletTransform::kLoopCrease:  // crease edges: predict_new_vertex takes the midpoint
        if (t == kInvalid) {
          out.add(a, 0.5);
          out.add(b, 0.5);
        } else {
          out.add(a, 0.375);
          out.add(b, 0.375);
          out.add(opposite(c, h), 0.125);
          out.add(opposite(c, t), 0.125);
        }
        break;
      case WaveletTransform::kButterfly:
      case WaveletTransform::kButterflyNormal:
      case WaveletTransform::kButterflyNormalCrease:
        butterfly::add_butterfly(ExplicitAdjacency{c}, h, &out);
        break;
    }
    out.finish();
  }

  // Update lists: every new vertex feeds both parents.
  s.update_offsets.assign(size_t{s.coarse_count} + 1, 0);
  for (const auto& p : parents) {
    ++s.update_offsets[p[0] + 1];
    ++s.update_offsets[p[1] + 1];
  }
  for (uint32_t v = 0; v < s.coarse_count; ++v) s.update_offsets[v + 1] += s.update_offsets[v];
  s.update_details.resize(s.update_offsets.back());
  std::vector<uint32_t> fill(s.update_offsets.begin(), s.update_offsets.end() - 1);
  for (uint32_t o = 0; o < count; ++o) {
    s.update_details[fill[parents[o][0]]++] = o;
    s.update_details[fill[parents[o][1]]++] = o;
  }
  if (update == WaveletUpdate::kLoopVertex) build_vertex_rule(&s);
  return s;
}

Vec3 predict_new_vertex(const LevelStencil& stencil, const LocalFrame& frame, bool crease,
                        const Vec3* even, uint32_t o) {
  const auto& fv = stencil.frame_vertices[o];
  const bool creased = crease && has_crease_rules(stencil.transform);
  if (creased) return 0.5 * (even[fv[0]] + even[fv[1]]);
  Vec3 p;
  for (uint32_t i = stencil.predict_offsets[o]; i < stencil.predict_offsets[o + 1]; ++i)
    p += stencil.predict_weights[i] * even[stencil.predict_vertices[i]];
  if (stencil.transform != WaveletTransform::kButterflyNormal &&
      stencil.transform != WaveletTransform::kButterflyNormalCrease) {
    return p;
  }
  const Vec3 mid = 0.5 * (even[fv[0]] + even[fv[1]]);
  return mid + dot(p - mid, frame.normal) * frame.normal;
}

void compute_frames(const LevelStencil& stencil, const std::vector<Vec3>& coarse,
                    std::vector<LocalFrame>* frames, std::vector<uint8_t>* crease) {
  const uint32_t count = stencil.new_count();
  frames->resize(count);
  for (uint32_t o = 0; o < count; ++o) {
    const auto& fv = stencil.frame_vertices[o];
    const Vec3* d = fv[3] == LevelStencil::kNone ? nullptr : &coarse[fv[3]];
    (*frames)[o] = local_frame(coarse[fv[0]], coarse[fv[1]], coarse[fv[2]], d);
  }
  if (!crease) return;
  crease->assign(count, 0);
  if (!has_crease_rules(stencil.transform)) return;
  for (uint32_t o = 0; o < count; ++o) {
    const auto& fv = stencil.frame_vertices[o];
    if (fv[3] == LevelStencil::kNone) continue;
    (*crease)[o] = is_crease_edge(coarse[fv[0]], coarse[fv[1]], coarse[fv[2]], coarse[fv[3]]);
  }
}

Status check_stencil_update(const LevelStencil& stencil, WaveletUpdate update, const char* who) {
  if (static_cast<int>(update) > static_cast<int>(WaveletUpdate::kLoopVertex)) {
    return Status(StatusCode::kInvalidArgument, std::string(who) + ": unknown update rule " +
                                                    std::to_string(static_cast<int>(update)));
  }
  if (!is_valid_wavelet_pair(stencil.transform, update)) {
    return Status(StatusCode::kInvalidArgument,
                  std::string(who) + ": the " + wavelet_transform_name(stencil.transform) +
                      " transform takes no " + wavelet_update_name(update) + " update");
  }
  if (update == WaveletUpdate::kLoopVertex &&
      stencil.vertex_weights.size() != stencil.coarse_count) {
    return Status(StatusCode::kInvalidArgument,
                  std::string(who) +
                      ": stencil built without the Loop vertex rule (pass the update to "
                      "build_level_stencil)");
  }
  return Status::ok();
}

Status synthesize_level(const LevelStencil& stencil, WaveletUpdate update,
                        const std::vector<Vec3>& coarse, const std::vector<Vec3>& local_details,
                        std::vector<Vec3>* fine) {
  if (coarse.size() != stencil.coarse_count || local_details.size() != stencil.new_count()) {
    return Status(StatusCode::kInvalidArgument,
                  "wavelet synthesis of level " + std::to_string(stencil.level) + ": got " +
                      std::to_string(coarse.size()) + " coarse positions and " +
                      std::to_string(local_details.size()) + " details, expected " +
                      std::to_string(stencil.coarse_count) + " and " +
                      std::to_string(stencil.new_count()));
  }
  SEMIWAVE_RETURN_IF_ERROR(check_stencil_update(stencil, update, "wavelet synthesis"));
  std::vector<LocalFrame> frames;
  std::vector<uint8_t> crease;
  compute_frames(stencil, coarse, &frames, &crease);
  fine->resize(stencil.fine_count);
  Vec3* x = fine->data();
  const uint32_t base = stencil.coarse_count;
  // World details go straight into the odd slots; evens start as the coarse positions.
  for (uint32_t o = 0; o < stencil.new_count(); ++o)
    x[base + o] = to_world(frames[o], local_details[o]);
  for (uint32_t e = 0; e < base; ++e) x[e] = coarse[e];
  if (update == WaveletUpdate::kEdgeEighth) {
    for (uint32_t e = 0; e < base; ++e) {
      Vec3 u;
      for (uint32_t i = stencil.update_offsets[e]; i < stencil.update_offsets[e + 1]; ++i)
        u += x[base + stencil.update_details[i]];
      x[e] -= 0.125 * u;
    }
  }
  for (uint32_t o = 0; o < stencil.new_count(); ++o)
    x[base + o] += predict_new_vertex(stencil, frames[o], crease[o] != 0, x, o);
  if (update == WaveletUpdate::kLoopVertex) {  // after the predict, which read the coarse c
    for (uint32_t e = 0; e < base; ++e) {
      const double w = stencil.vertex_weights[e];
      if (w == 0.0) continue;
      Vec3 sum;
      for (uint32_t i = stencil.vertex_offsets[e]; i < stencil.vertex_offsets[e + 1]; ++i)
        sum += x[base + stencil.vertex_details[i]] - coarse[e];
      x[e] = coarse[e] + w * sum;
    }
  }
  return Status::ok();
}

Status synthesize_level(WaveletTransform transform, const SemiRegularHierarchy& hierarchy,
                        int level, const std::vector<Vec3>& coarse,
                        const std::vector<Vec3>& local_details, std::vector<Vec3>* fine,
                        WaveletUpdate update) {
  auto stencil = build_level_stencil(transform, hierarchy, level, update);
  if (!stencil.is_ok()) return stencil.status();
  return synthesize_level(stencil.value(), update, coarse, local_details, fine);
}

}  // namespace semiwave
