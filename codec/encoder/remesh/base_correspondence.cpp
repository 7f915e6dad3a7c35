#include "codec/encoder/remesh/base_correspondence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>

namespace semiwave {

BaseFaceMap identity_face_map(size_t face_count) {
  BaseFaceMap map;
  map.domain_face.resize(face_count);
  map.corner.assign(face_count, {0, 1, 2});
  for (size_t f = 0; f < face_count; ++f) map.domain_face[f] = static_cast<uint32_t>(f);
  return map;
}

Result<BaseFaceMap> match_base_meshes(const TriMesh& domain_base, const TriMesh& decoded,
                                      double tolerance) {
  const size_t n = domain_base.positions.size();
  if (decoded.positions.size() != n || decoded.triangles.size() != domain_base.triangles.size()) {
    return Status(StatusCode::kInternal,
                  "decoded base mesh has " + std::to_string(decoded.positions.size()) +
                      " vertices and " + std::to_string(decoded.triangles.size()) +
                      " faces, expected " + std::to_string(n) + " and " +
                      std::to_string(domain_base.triangles.size()));
  }
  // Candidates of each decoded vertex: the domain vertices within `tolerance`, through a sort
  // on x (base meshes are small; O(n log n + n k) for well-spread sites).
  std::vector<uint32_t> by_x(n);
  for (uint32_t i = 0; i < n; ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(), [&](uint32_t a, uint32_t b) {
    return domain_base.positions[a].x < domain_base.positions[b].x;
  });
  std::vector<std::vector<std::pair<double, uint32_t>>> candidates(n);  // (distance^2, vertex)
  for (uint32_t i = 0; i < n; ++i) {
    const Vec3& p = decoded.positions[i];
    auto lo =
        std::lower_bound(by_x.begin(), by_x.end(), p.x - tolerance,
                         [&](uint32_t a, double x) { return domain_base.positions[a].x < x; });
    for (auto it = lo; it != by_x.end() && domain_base.positions[*it].x <= p.x + tolerance; ++it) {
      const double d = squared_norm(domain_base.positions[*it] - p);
      if (d <= tolerance * tolerance) candidates[i].push_back({d, *it});
    }
    std::sort(candidates[i].begin(), candidates[i].end());
    if (candidates[i].empty()) {
      return Status(StatusCode::kInternal, "decoded base vertex " + std::to_string(i) +
                                               " has no base-domain vertex within " +
                                               std::to_string(tolerance));
    }
  }
  // Sites closer than Draco's quantization cell leave a vertex two candidates: connectivity
  // decides. Propagate: a vertex with one free candidate takes it; a decoded face with two
  // matched corners names its third (the domain face on that oriented edge). Only when neither
  // applies does the nearest free candidate of the least ambiguous vertex decide.
  constexpr uint32_t kUnset = UINT32_MAX;
  std::unordered_map<uint64_t, uint32_t> third_of_edge;  // domain (a -> b) -> c of face (a, b, c)
  auto edge_key = [](uint32_t a, uint32_t b) { return (uint64_t{a} << 32) | b; };
  for (const Triangle& t : domain_base.triangles) {
    for (int k = 0; k < 3; ++k) third_of_edge[edge_key(t[k], t[(k + 1) % 3])] = t[(k + 2) % 3];
  }
  std::vector<uint32_t> to_domain_vertex(n, kUnset), owner(n, kUnset);
  auto assign = [&](uint32_t i, uint32_t v) {
    to_domain_vertex[i] = v;
    owner[v] = i;
  };
  auto is_candidate = [&](uint32_t i, uint32_t v) {
    for (const auto& c : candidates[i])
      if (c.second == v) return true;
    return false;
  };
  size_t matched = 0;
  while (matched < n) {
    bool progress = false;
    for (uint32_t i = 0; i < n; ++i) {
      if (to_domain_vertex[i] != kUnset) continue;
      uint32_t free = kUnset, free_count = 0;
      for (const auto& c : candidates[i]) {
        if (owner[c.second] == kUnset && free_count++ == 0) free = c.second;
      }
      if (free_count == 0) {
        return Status(StatusCode::kInternal, "decoded base vertex " + std::to_string(i) +
                                                 " matches no unique base-domain vertex within " +
                                                 std::to_string(tolerance));
      }
      if (free_count == 1) {
        assign(i, free);
        ++matched;
        progress = true;
      }
    }
    for (const Triangle& t : decoded.triangles) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = to_domain_vertex[t[k]], b = to_domain_vertex[t[(k + 1) % 3]];
        const uint32_t c = t[(k + 2) % 3];
        if (a == kUnset || b == kUnset || to_domain_vertex[c] != kUnset) continue;
        const auto it = third_of_edge.find(edge_key(a, b));
        if (it != third_of_edge.end() && owner[it->second] == kUnset &&
            is_candidate(c, it->second)) {
          assign(c, it->second);
          ++matched;
          progress = true;
        }
      }
    }
    if (progress || matched == n) continue;
    // Fallback: the unmatched vertex whose nearest free candidate is relatively the clearest.
    uint32_t pick = kUnset, pick_vertex = kUnset;
    double pick_distance = std::numeric_limits<double>::infinity();
    for (uint32_t i = 0; i < n; ++i) {
      if (to_domain_vertex[i] != kUnset) continue;
      for (const auto& c : candidates[i]) {
        if (owner[c.second] != kUnset) continue;
        if (c.first < pick_distance) {
          pick_distance = c.first;
          pick = i;
          pick_vertex = c.second;
        }
        break;
      }
    }
    assign(pick, pick_vertex);
    ++matched;
  }
  std::map<std::array<uint32_t, 3>, uint32_t> domain_faces;  // key: rotated so the min is first
  auto rotate_min_first = [](Triangle t) {
    while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
    return t;
  };
  for (uint32_t f = 0; f < domain_base.triangles.size(); ++f) {
    domain_faces.emplace(rotate_min_first(domain_base.triangles[f]), f);
  }
  BaseFaceMap map;
  map.domain_face.resize(decoded.triangles.size());
  map.corner.resize(decoded.triangles.size());
  std::vector<char> used(domain_base.triangles.size(), 0);
  for (uint32_t f = 0; f < decoded.triangles.size(); ++f) {
    Triangle t;
    for (int k = 0; k < 3; ++k) t[k] = to_domain_vertex[decoded.triangles[f][k]];
    auto it = domain_faces.find(rotate_min_first(t));
    if (it == domain_faces.end() || used[it->second]) {
      return Status(StatusCode::kInternal,
                    "decoded base face " + std::to_string(f) +
                        " is not a base-domain face with the same orientation");
    }
    used[it->second] = 1;
    map.domain_face[f] = it->second;
    const Triangle& d = domain_base.triangles[it->second];
    for (int k = 0; k < 3; ++k) {
      for (uint8_t c = 0; c < 3; ++c) {
        if (d[c] == t[k]) map.corner[f][k] = c;
      }
    }
  }
  return map;
}

BaseFaceMap compose_face_maps(const BaseFaceMap& first, const BaseFaceMap& second) {
  BaseFaceMap out;
  out.domain_face.resize(first.domain_face.size());
  out.corner.resize(first.corner.size());
  for (size_t f = 0; f < first.domain_face.size(); ++f) {
    const uint32_t middle = first.domain_face[f];
    out.domain_face[f] = second.domain_face[middle];
    for (int k = 0; k < 3; ++k) out.corner[f][k] = second.corner[middle][first.corner[f][k]];
  }
  return out;
}

DomainPoint to_domain(const BaseFaceMap& map, const DomainPoint& p) {
  const double b[3] = {1.0 - p.u - p.v, p.u, p.v};
  double d[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; ++k) d[map.corner[p.face][k]] = b[k];
  return {map.domain_face[p.face], d[1], d[2]};
}

}  // namespace semiwave
