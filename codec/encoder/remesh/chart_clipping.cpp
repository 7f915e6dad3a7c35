#include "codec/encoder/remesh/chart_clipping.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

namespace semiwave {
namespace {

// How a vertex of a clipped piece arises; equal keys are the same point.
struct Key {
  enum Kind : uint8_t { kVertex, kCrossing, kCorner, kCentre } kind;
  uint32_t a, b, c;  // vertex: (v); crossing: (p < q, side); corner: (k); centre: (serial)
  bool operator<(const Key& o) const {
    return std::tie(kind, a, b, c) < std::tie(o.kind, o.a, o.b, o.c);
  }
};

// A polygon corner and what the polygon edge leaving it lies on.
struct Corner {
  Key key;
  Vec2 uv;
  Vec3 xyz;
  bool on_chart_edge;  // the outgoing edge lies on chart edge (edge_p, edge_q)
  uint32_t edge_p, edge_q;
  int line;  // ... or on side `line` of the region
};

class Clipper {
 public:
  Clipper(const ChartGrid& grid, const std::array<Vec2, 3>& region)
      : chart_(grid.chart()), region_(region) {
    scale_ = std::max(
        {norm(region[1] - region[0]), norm(region[2] - region[1]), norm(region[0] - region[2])});
  }

  // Signed distance-like side of p against side k (>= 0 inside), snapped to 0 near the line.
  double side(int k, Vec2 p) const {
    const Vec2 a = region_[k], b = region_[(k + 1) % 3];
    const double s = cross(b - a, p - a) / std::max(norm(b - a), 1e-300);
    return std::abs(s) <= 1e-11 * scale_ ? 0.0 : s;
  }

  void clip_triangle(uint32_t t) {
    const Triangle& tri = chart_.triangles[t];
    std::vector<Corner> poly;
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = tri[k], w = tri[(k + 1) % 3];
      poly.push_back({{Key::kVertex, v, 0, 0}, chart_.uv[v], chart_.xyz[v], true, v, w, -1});
    }
    for (int k = 0; k < 3 && poly.size() >= 3; ++k) poly = clip(poly, k, t);
    if (poly.size() < 3) return;
    emit(poly, t);
  }

  Chart take() { return std::move(out_); }

 private:
  std::vector<Corner> clip(const std::vector<Corner>& poly, int k, uint32_t t) {
    std::vector<Corner> out;
    const size_t n = poly.size();
    std::vector<double> s(n);
    for (size_t i = 0; i < n; ++i) s[i] = side(k, poly[i].uv);
    for (size_t i = 0; i < n; ++i) {
      const Corner& p = poly[i];
      const Corner& q = poly[(i + 1) % n];
      const double sp = s[i], sq = s[(i + 1) % n];
      if (sp >= 0) {
        Corner kept = p;
        if (sq < 0 && sp == 0) {  // leaves along the side: the edge to the re-entry is on it
          kept.on_chart_edge = false;
          kept.line = k;
        }
        out.push_back(kept);
      }
      if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) {
        Corner x = crossing(p, sp, q, sq, k, t);
        if (sp > 0) {  // leaving: the boundary continues along side k
          x.on_chart_edge = false;
          x.line = k;
        } else {
          x.on_chart_edge = p.on_chart_edge;
          x.edge_p = p.edge_p;
          x.edge_q = p.edge_q;
          x.line = p.line;
        }
        out.push_back(x);
      }
    }
    return out;
  }

  // The point where polygon edge p-q (on a chart edge or a region side) meets side k.
  Corner crossing(const Corner& p, double sp, const Corner& q, double sq, int k, uint32_t t) {
    Corner x{};
    if (p.on_chart_edge) {
      // Computed from the chart edge's endpoints in a fixed order, so both pieces that share
      // the edge get the same bits.
      const uint32_t a = std::min(p.edge_p, p.edge_q), b = std::max(p.edge_p, p.edge_q);
      const double sa = side(k, chart_.uv[a]), sb = side(k, chart_.uv[b]);
      const double w = sa / (sa - sb);
      x.key = {Key::kCrossing, a, b, static_cast<uint32_t>(k)};
      x.uv = chart_.uv[a] + w * (chart_.uv[b] - chart_.uv[a]);
      x.xyz = chart_.xyz[a] + w * (chart_.xyz[b] - chart_.xyz[a]);
    } else {
      // Two region sides meet at a region corner.
      const int l = p.line;
      const int corner = (l + 1) % 3 == k ? k : l;
      x.key = {Key::kCorner, static_cast<uint32_t>(corner), 0, 0};
      x.uv = region_[corner];
      x.xyz = point_in(t, x.uv);
      (void)sp;
      (void)sq;
      (void)q;
    }
    return x;
  }

  Vec3 point_in(uint32_t t, Vec2 p) const {
    const Triangle& tri = chart_.triangles[t];
    const Vec2 a = chart_.uv[tri[0]], b = chart_.uv[tri[1]], c = chart_.uv[tri[2]];
    const double area = cross(b - a, c - a);
    const double wb = cross(p - a, c - a) / area, wc = cross(b - a, p - a) / area;
    return (1.0 - wb - wc) * chart_.xyz[tri[0]] + wb * chart_.xyz[tri[1]] + wc * chart_.xyz[tri[2]];
  }

  uint32_t vertex(const Corner& c) {
    auto [it, inserted] = index_.emplace(c.key, static_cast<uint32_t>(out_.uv.size()));
    if (inserted) {
      out_.uv.push_back(c.uv);
      out_.xyz.push_back(c.xyz);
    }
    return it->second;
  }

  void emit(std::vector<Corner>& poly, uint32_t t) {
    // Drop repeated keys (a corner reached twice) and check the piece has area.
    std::vector<Corner> clean;
    for (const Corner& c : poly) {
      if (clean.empty() || clean.back().key < c.key || c.key < clean.back().key) clean.push_back(c);
    }
    while (clean.size() > 1 && !(clean.front().key < clean.back().key) &&
           !(clean.back().key < clean.front().key)) {
      clean.pop_back();
    }
    if (clean.size() < 3) return;
    const size_t n = clean.size();
    double area = 0.0;
    for (size_t i = 0; i < n; ++i) area += cross(clean[i].uv, clean[(i + 1) % n].uv);
    if (area <= 1e-20 * scale_ * scale_) return;
    std::vector<uint32_t> ids(n);
    for (size_t i = 0; i < n; ++i) ids[i] = vertex(clean[i]);
    bool collinear = false;
    for (size_t i = 0; i < n && !collinear; ++i) {
      const Vec2 a = clean[i].uv, b = clean[(i + 1) % n].uv, c = clean[(i + 2) % n].uv;
      collinear = cross(b - a, c - b) <= 1e-14 * scale_ * scale_;
    }
    if (n == 3 || !collinear) {
      for (size_t i = 1; i + 1 < n; ++i) out_.triangles.push_back({ids[0], ids[i], ids[i + 1]});
      return;
    }
    Vec2 centre{0, 0};
    for (const Corner& c : clean) centre = centre + (1.0 / static_cast<double>(n)) * c.uv;
    const Corner mid{
        {Key::kCentre, centres_++, 0, 0}, centre, point_in(t, centre), false, 0, 0, -1};
    const uint32_t m = vertex(mid);
    for (size_t i = 0; i < n; ++i) {
      const Vec2 a = clean[i].uv, b = clean[(i + 1) % n].uv;
      if (cross(a - centre, b - centre) > 0)
        out_.triangles.push_back({m, ids[i], ids[(i + 1) % n]});
    }
  }

  const Chart& chart_;
  std::array<Vec2, 3> region_;
  double scale_ = 1.0;
  std::map<Key, uint32_t> index_;
  uint32_t centres_ = 0;
  Chart out_;
};

}  // namespace

Chart clip_chart(const ChartGrid& grid, const std::array<Vec2, 3>& region) {
  Clipper clipper(grid, region);
  Vec2 lo = region[0], hi = region[0];
  for (const Vec2& r : region) {
    lo = {std::min(lo.x, r.x), std::min(lo.y, r.y)};
    hi = {std::max(hi.x, r.x), std::max(hi.y, r.y)};
  }
  std::vector<uint32_t> candidates;
  grid.for_candidates(lo, hi, [&](uint32_t t) { candidates.push_back(t); });
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (uint32_t t : candidates) clipper.clip_triangle(t);
  return clipper.take();
}

}  // namespace semiwave
