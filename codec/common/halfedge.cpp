#include "codec/common/halfedge.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <unordered_map>

namespace semiwave {
namespace {

uint64_t directed_key(uint32_t a, uint32_t b) { return (uint64_t{a} << 32) | b; }

}  // namespace

Result<HalfedgeConnectivity> HalfedgeConnectivity::build(size_t vertex_count,
                                                         const std::vector<Triangle>& triangles) {
  HalfedgeConnectivity c;
  c.triangles_ = &triangles;
  const size_t hcount = triangles.size() * 3;
  c.twin_.assign(hcount, kInvalid);
  c.edge_of_.assign(hcount, kInvalid);
  c.outgoing_.assign(vertex_count, kInvalid);

  std::unordered_map<uint64_t, uint32_t> directed;
  directed.reserve(hcount * 2);
  for (uint32_t f = 0; f < triangles.size(); ++f) {
    const Triangle& t = triangles[f];
    for (int k = 0; k < 3; ++k) {
      if (t[k] >= vertex_count) {
        return Status(StatusCode::kInvalidMesh, "face " + std::to_string(f) +
                                                    " references vertex " + std::to_string(t[k]) +
                                                    " of " + std::to_string(vertex_count));
      }
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      return Status(StatusCode::kInvalidMesh, "face " + std::to_string(f) + " repeats a vertex");
    }
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t h = 3 * f + k;
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      if (!directed.emplace(directed_key(a, b), h).second) {
        return Status(StatusCode::kInvalidMesh, "non-manifold or inconsistently oriented edge (" +
                                                    std::to_string(a) + ", " + std::to_string(b) +
                                                    ") at face " + std::to_string(f));
      }
    }
  }
  for (uint32_t h = 0; h < hcount; ++h) {
    const uint32_t a = c.from_vertex(h), b = c.to_vertex(h);
    auto it = directed.find(directed_key(b, a));
    if (it != directed.end()) c.twin_[h] = it->second;
    if (c.edge_of_[h] == kInvalid) {
      const auto e = static_cast<uint32_t>(c.edge_halfedge_.size());
      c.edge_halfedge_.push_back(h);
      c.edge_of_[h] = e;
      if (c.twin_[h] != kInvalid) c.edge_of_[c.twin_[h]] = e;
    }
  }
  // Three faces on an undirected edge show up as a twin that does not point back.
  for (uint32_t h = 0; h < hcount; ++h) {
    const uint32_t t = c.twin_[h];
    if (t != kInvalid && c.twin_[t] != h) {
      return Status(StatusCode::kInvalidMesh, "non-manifold edge (" +
                                                  std::to_string(c.from_vertex(h)) + ", " +
                                                  std::to_string(c.to_vertex(h)) + ")");
    }
  }

  // Outgoing halfedge: prefer one on the boundary so that ccw rotation sees the whole fan.
  std::vector<uint32_t> incident(vertex_count, 0);
  for (uint32_t h = 0; h < hcount; ++h) {
    const uint32_t v = c.from_vertex(h);
    ++incident[v];
    if (c.outgoing_[v] == kInvalid || c.twin_[h] == kInvalid) c.outgoing_[v] = h;
  }
  // A manifold vertex's faces form one fan: the rotation from outgoing_ visits all.
  for (uint32_t v = 0; v < vertex_count; ++v) {
    if (c.outgoing_[v] == kInvalid) continue;
    uint32_t seen = 0;
    uint32_t h = c.outgoing_[v];
    do {
      ++seen;
      h = c.rotate_ccw(h);
    } while (h != kInvalid && h != c.outgoing_[v] && seen <= incident[v]);
    if (seen != incident[v]) {
      return Status(StatusCode::kInvalidMesh, "non-manifold vertex " + std::to_string(v) +
                                                  ": its " + std::to_string(incident[v]) +
                                                  " faces form more than one fan");
    }
  }
  return c;
}

std::vector<uint32_t> HalfedgeConnectivity::outgoing_halfedges(uint32_t v) const {
  std::vector<uint32_t> out;
  const uint32_t start = outgoing_[v];
  if (start == kInvalid) return out;
  uint32_t h = start;
  do {
    out.push_back(h);
    h = rotate_ccw(h);
  } while (h != kInvalid && h != start);
  return out;
}

std::vector<uint32_t> HalfedgeConnectivity::one_ring(uint32_t v) const {
  std::vector<uint32_t> ring;
  const std::vector<uint32_t> hs = outgoing_halfedges(v);
  ring.reserve(hs.size() + 1);
  for (uint32_t h : hs) ring.push_back(to_vertex(h));
  // A boundary fan ends with the far vertex of its last face's incoming boundary edge.
  if (!hs.empty() && twin_[hs.front()] == kInvalid) ring.push_back(from_vertex(prev(hs.back())));
  return ring;
}

uint32_t HalfedgeConnectivity::valence(uint32_t v) const {
  return static_cast<uint32_t>(one_ring(v).size());
}

std::vector<std::vector<uint32_t>> HalfedgeConnectivity::boundary_loops() const {
  std::vector<std::vector<uint32_t>> loops;
  std::vector<char> visited(twin_.size(), 0);
  for (uint32_t h0 = 0; h0 < twin_.size(); ++h0) {
    if (twin_[h0] != kInvalid || visited[h0]) continue;
    std::vector<uint32_t> loop;
    uint32_t h = h0;
    // Boundary halfedges run with the face on their left; the loop continues at the
    // boundary halfedge that leaves to_vertex(h), found by rotating clockwise there.
    while (!visited[h]) {
      visited[h] = 1;
      loop.push_back(from_vertex(h));
      // The boundary halfedge leaving to_vertex(h): rotate clockwise from next(h).
      uint32_t g = next(h);
      while (twin_[g] != kInvalid) g = next(twin_[g]);
      h = g;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<uint32_t> HalfedgeConnectivity::face_components(uint32_t* component_count) const {
  const auto fcount = static_cast<uint32_t>(face_count());
  std::vector<uint32_t> parent(fcount);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  // Faces sharing a vertex are connected (manifold: sharing a vertex implies a fan path).
  std::vector<uint32_t> first_face(vertex_count(), kInvalid);
  for (uint32_t h = 0; h < twin_.size(); ++h) {
    const uint32_t v = from_vertex(h);
    const uint32_t f = face(h);
    if (first_face[v] == kInvalid) {
      first_face[v] = f;
    } else {
      parent[find(f)] = find(first_face[v]);
    }
  }
  std::vector<uint32_t> label(fcount, kInvalid);
  std::vector<uint32_t> root_label(fcount, kInvalid);
  uint32_t count = 0;
  for (uint32_t f = 0; f < fcount; ++f) {
    const uint32_t r = find(f);
    if (root_label[r] == kInvalid) root_label[r] = count++;
    label[f] = root_label[r];
  }
  if (component_count) *component_count = count;
  return label;
}

}  // namespace semiwave
