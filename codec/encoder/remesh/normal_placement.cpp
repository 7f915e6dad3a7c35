#include "codec/encoder/remesh/normal_placement.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>

#include "codec/encoder/remesh/chart_bvh.h"
#include "codec/encoder/remesh/chart_grid.h"

namespace semiwave {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Whether q lies in the ccw triangle (a, b, c), up to a rounding margin.
bool inside(Vec2 q, Vec2 a, Vec2 b, Vec2 c) {
  const double area = cross(b - a, c - a);
  if (!(area > 0)) return false;
  const double margin = -1e-12 * area;
  return cross(b - a, q - a) >= margin && cross(c - b, q - b) >= margin &&
         cross(a - c, q - c) >= margin;
}

uint64_t edge_key(uint32_t a, uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(a) << 32) | b;
}

}  // namespace

Status place_normal(const BaseDomain& domain, const SemiRegularHierarchy& hierarchy,
                    const BaseFaceMap& face_map, int first_level, double max_distance_ratio,
                    std::vector<Vec3>* positions, std::vector<double>* level_seconds,
                    NormalPlacementStats* stats) {
  if (first_level < 1) return Status(StatusCode::kInvalidArgument, "first_level must be >= 1");
  if (!(max_distance_ratio > 0)) {
    return Status(StatusCode::kInvalidArgument, "max_distance_ratio must be > 0");
  }
  const int levels = hierarchy.levels();
  if (first_level > levels) return Status::ok();
  const uint32_t faces = hierarchy.base_face_count();
  const uint32_t e0 = hierarchy.base_edge_count();
  const std::vector<DomainPoint>& points = hierarchy.domain_points();
  std::vector<Vec3>& pos = *positions;

  // Which vertices lie inside a base face (not on a base edge or vertex).
  std::vector<char> interior(pos.size(), 0);
  for (int l = 1; l <= levels; ++l) {
    const uint32_t first_interior = hierarchy.vertex_count(l - 1) + e0 * (uint32_t{1} << (l - 1));
    for (uint32_t v = first_interior; v < hierarchy.vertex_count(l); ++v) interior[v] = 1;
  }

  std::vector<std::unique_ptr<ChartBvh>> bvhs(faces);
  std::vector<std::unique_ptr<ChartGrid>> grids(faces);
  auto chart_of = [&](uint32_t f) -> const Chart& {
    return domain.charts[face_map.domain_face[f]];
  };
  auto bvh = [&](uint32_t f) -> const ChartBvh& {
    if (!bvhs[f]) bvhs[f] = std::make_unique<ChartBvh>(chart_of(f));
    return *bvhs[f];
  };
  auto grid = [&](uint32_t f) -> const ChartGrid& {
    if (!grids[f]) grids[f] = std::make_unique<ChartGrid>(chart_of(f));
    return *grids[f];
  };

  // Chart position of vertex v in hierarchy face f: interior vertices once, vertices on the
  // face's border per face (they sit on the border of every chart that holds them).
  std::vector<Vec2> uv(pos.size());
  std::vector<char> has_uv(pos.size(), 0);
  std::unordered_map<uint64_t, Vec2> border_uv;
  auto locate_uv = [&](uint32_t f, uint32_t v) {
    return bvh(f).uv(bvh(f).closest(pos[v], nullptr));
  };
  auto uv_in = [&](uint32_t f, uint32_t v) -> Vec2 {
    if (interior[v]) {
      if (!has_uv[v]) {
        uv[v] = locate_uv(f, v);
        has_uv[v] = 1;
      }
      return uv[v];
    }
    const uint64_t key = static_cast<uint64_t>(f) * pos.size() + v;
    auto it = border_uv.find(key);
    if (it != border_uv.end()) return it->second;
    const Vec2 q = locate_uv(f, v);
    border_uv.emplace(key, q);
    return q;
  };

  std::vector<ChartBvh::Hit> hits;
  std::vector<char> pierced(pos.size(), 0);
  for (int level = first_level; level <= levels; ++level) {
    const auto start = std::chrono::steady_clock::now();
    const uint32_t first_new = hierarchy.vertex_count(level - 1);
    const uint32_t first_interior = first_new + e0 * (uint32_t{1} << (level - 1));
    const uint32_t end_new = hierarchy.vertex_count(level);
    const auto& parents = hierarchy.parents(level);
    std::unordered_map<uint64_t, uint32_t> midpoint;
    midpoint.reserve(end_new - first_interior);
    for (uint32_t m = first_interior; m < end_new; ++m) {
      const auto& p = parents[m - first_new];
      midpoint.emplace(edge_key(p[0], p[1]), m);
    }
    // The vertices opposite each interior midpoint's parent edge: the ccw triangles
    // (a, b, opposite[0]) and (b, a, opposite[1]) with (a, b) its parents in order.
    std::vector<std::array<uint32_t, 2>> opposite(end_new - first_interior,
                                                  {UINT32_MAX, UINT32_MAX});
    for (const Triangle& t : hierarchy.triangles(level - 1)) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
        auto it = midpoint.find(edge_key(a, b));
        if (it == midpoint.end()) continue;
        const auto& p = parents[it->second - first_new];
        opposite[it->second - first_interior][p[0] == a ? 0 : 1] = c;
      }
    }
    auto fall_back = [&](uint32_t m) {
      const uint32_t f = points[m].face;
      const auto& p = parents[m - first_new];
      uv[m] = 0.5 * (uv_in(f, p[0]) + uv_in(f, p[1]));
      has_uv[m] = 1;
      pos[m] = locate_in_chart(grid(f), uv[m]);
    };
    std::vector<Vec3> predicted_normal(end_new - first_interior);
    for (uint32_t m = first_interior; m < end_new; ++m) {
      const uint32_t f = points[m].face;
      const uint32_t a = parents[m - first_new][0], b = parents[m - first_new][1];
      const uint32_t c = opposite[m - first_interior][0], d = opposite[m - first_interior][1];
      if (c == UINT32_MAX || d == UINT32_MAX) {
        return Status(StatusCode::kInternal, "level " + std::to_string(level) + ": vertex " +
                                                 std::to_string(m) + " lacks its parent faces");
      }
      const Vec3 &xa = pos[a], &xb = pos[b];
      const Vec3 normal = normalized(cross(xb - xa, pos[c] - xa) + cross(xa - xb, pos[d] - xb));
      const double reach = max_distance_ratio * distance(xa, xb);
      bool found = false;
      if (normal != Vec3{} && reach > 0) {
        const Vec3 predicted = 0.5 * (xa + xb);
        bvh(f).pierce(predicted, normal, reach, &hits);
        const Vec2 ua = uv_in(f, a), ub = uv_in(f, b), uc = uv_in(f, c), ud = uv_in(f, d);
        double best = HUGE_VAL;
        for (const ChartBvh::Hit& h : hits) {
          if (!(std::fabs(h.t) < best)) continue;
          const Vec2 q = bvh(f).uv(h);
          if (!inside(q, ua, ub, uc) && !inside(q, ub, ua, ud)) continue;
          best = std::fabs(h.t);
          uv[m] = q;
          pos[m] = bvh(f).xyz(h);
          found = true;
        }
      }
      if (found) {
        predicted_normal[m - first_interior] = normal;
        has_uv[m] = 1;
        pierced[m] = 1;
        ++stats->pierced;
      } else {
        ++stats->missed;
        fall_back(m);
      }
    }
    // Flip check in the charts: level triangles come in blocks of 4^level per base face.
    const std::vector<Triangle>& tris = hierarchy.triangles(level);
    const size_t per_face = size_t{1} << (2 * level);
    // Each triangle's neighbours across its sides (UINT32_MAX on a boundary).
    std::vector<std::array<uint32_t, 3>> neighbour(tris.size(),
                                                   {UINT32_MAX, UINT32_MAX, UINT32_MAX});
    {
      std::vector<std::pair<uint64_t, uint32_t>> sides;
      sides.reserve(3 * tris.size());
      for (size_t t = 0; t < tris.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
          sides.emplace_back(edge_key(tris[t][k], tris[t][(k + 1) % 3]),
                             static_cast<uint32_t>(3 * t + k));
        }
      }
      std::sort(sides.begin(), sides.end());
      for (size_t i = 0; i + 1 < sides.size(); ++i) {
        if (sides[i].first != sides[i + 1].first) continue;
        const uint32_t s0 = sides[i].second, s1 = sides[i + 1].second;
        neighbour[s0 / 3][s0 % 3] = s1 / 3;
        neighbour[s1 / 3][s1 % 3] = s0 / 3;
      }
    }
    auto unit_normal = [&](uint32_t t) {
      const Triangle& tri = tris[t];
      return normalized(cross(pos[tri[1]] - pos[tri[0]], pos[tri[2]] - pos[tri[0]]));
    };
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t t = 0; t < tris.size(); ++t) {
        const Triangle& tri = tris[t];
        auto now = [&](uint32_t v) { return v >= first_new && pierced[v]; };
        if (!now(tri[0]) && !now(tri[1]) && !now(tri[2])) continue;
        const auto f = static_cast<uint32_t>(t / per_face);
        const Vec2 u0 = uv_in(f, tri[0]), u1 = uv_in(f, tri[1]), u2 = uv_in(f, tri[2]);
        bool flipped = !(cross(u1 - u0, u2 - u0) > 0);
        // On the surface too: facing away from the predicted normal of a pierced corner, or
        // folded onto a neighbour (normals more than 90 degrees apart).
        const Vec3 n = unit_normal(static_cast<uint32_t>(t));
        for (uint32_t v : tri) {
          if (now(v) && v >= first_interior &&
              !(dot(n, predicted_normal[v - first_interior]) > 0)) {
            flipped = true;
          }
        }
        for (uint32_t o : neighbour[t]) {
          if (o != UINT32_MAX && dot(n, unit_normal(o)) < 0) flipped = true;
        }
        if (!flipped) continue;
        for (uint32_t v : tri) {
          if (!now(v)) continue;
          pierced[v] = 0;
          --stats->pierced;
          ++stats->flip_reverted;
          fall_back(v);
        }
        changed = true;
      }
    }
    (*level_seconds)[level] += seconds_since(start);
  }
  return Status::ok();
}

}  // namespace semiwave
