#include "codec/common/halfedge.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace semiwave {
namespace {

// Outgoing halfedges of every vertex (compressed rows), each row sorted by (to vertex,
// halfedge): twins and repeated directed edges are found by binary search, without hashing.
struct OutgoingRows {
  std::vector<uint32_t> start;     // row of vertex v: [start[v], start[v + 1])
  std::vector<uint64_t> to_and_h;  // (to vertex << 32) | halfedge

  // The halfedge a -> b, or kInvalid.
  uint32_t find(uint32_t a, uint32_t b) const {
    const auto first = to_and_h.begin() + start[a], last = to_and_h.begin() + start[a + 1];
    const auto it = std::lower_bound(first, last, uint64_t{b} << 32);
    if (it == last || (*it >> 32) != b) return HalfedgeConnectivity::kInvalid;
    return static_cast<uint32_t>(*it);
  }
};

// Rows over the first `faces` triangles (all of whose vertices are < vertex_count).
OutgoingRows outgoing_rows(size_t vertex_count, const std::vector<Triangle>& triangles,
                           size_t faces) {
  OutgoingRows rows;
  rows.start.assign(vertex_count + 1, 0);
  for (size_t f = 0; f < faces; ++f) {
    for (uint32_t v : triangles[f]) ++rows.start[v + 1];
  }
  for (size_t v = 0; v < vertex_count; ++v) rows.start[v + 1] += rows.start[v];
  rows.to_and_h.resize(3 * faces);
  std::vector<uint32_t> fill(rows.start.begin(), rows.start.end() - 1);
  for (size_t f = 0; f < faces; ++f) {
    const Triangle& t = triangles[f];
    for (uint32_t k = 0; k < 3; ++k) {
      const auto h = static_cast<uint32_t>(3 * f + k);
      rows.to_and_h[fill[t[k]]++] = (uint64_t{t[(k + 1) % 3]} << 32) | h;
    }
  }
  for (size_t v = 0; v < vertex_count; ++v) {
    std::sort(rows.to_and_h.begin() + rows.start[v], rows.to_and_h.begin() + rows.start[v + 1]);
  }
  return rows;
}

}  // namespace

Result<HalfedgeConnectivity> HalfedgeConnectivity::build(size_t vertex_count,
                                                         const std::vector<Triangle>& triangles) {
  HalfedgeConnectivity c;
  c.triangles_ = &triangles;
  const size_t hcount = triangles.size() * 3;
  c.twin_.assign(hcount, kInvalid);
  c.edge_of_.assign(hcount, kInvalid);
  c.outgoing_.assign(vertex_count, kInvalid);

  // The first face with a vertex out of range or repeated; the faces before it are indexed.
  size_t valid_faces = triangles.size();
  Status face_error = Status::ok();
  for (uint32_t f = 0; f < triangles.size() && face_error.is_ok(); ++f) {
    const Triangle& t = triangles[f];
    for (int k = 0; k < 3 && face_error.is_ok(); ++k) {
      if (t[k] >= vertex_count) {
        face_error = Status(StatusCode::kInvalidMesh,
                            "face " + std::to_string(f) + " references vertex " +
                                std::to_string(t[k]) + " of " + std::to_string(vertex_count));
      }
    }
    if (face_error.is_ok() && (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])) {
      face_error =
          Status(StatusCode::kInvalidMesh, "face " + std::to_string(f) + " repeats a vertex");
    }
    if (!face_error.is_ok()) valid_faces = f;
  }
  const OutgoingRows rows = outgoing_rows(vertex_count, triangles, valid_faces);
  // A directed edge seen twice: the later halfedge of the first such pair, as a face-order scan
  // meets it (before the first invalid face, which that scan would meet later).
  uint32_t repeated = kInvalid;
  for (size_t v = 0; v < vertex_count; ++v) {
    for (uint32_t i = rows.start[v] + 1; i < rows.start[v + 1]; ++i) {
      if ((rows.to_and_h[i - 1] >> 32) == (rows.to_and_h[i] >> 32)) {
        repeated = std::min(repeated, static_cast<uint32_t>(rows.to_and_h[i]));
      }
    }
  }
  if (repeated != kInvalid) {
    return Status(StatusCode::kInvalidMesh, "non-manifold or inconsistently oriented edge (" +
                                                std::to_string(c.from_vertex(repeated)) + ", " +
                                                std::to_string(c.to_vertex(repeated)) +
                                                ") at face " + std::to_string(repeated / 3));
  }
  if (!face_error.is_ok()) return face_error;
  for (uint32_t h = 0; h < hcount; ++h) {
    const uint32_t a = c.from_vertex(h), b = c.to_vertex(h);
    c.twin_[h] = rows.find(b, a);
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
  c.index_edges_and_outgoing();
  std::vector<uint32_t> incident(vertex_count, 0);
  for (uint32_t h = 0; h < hcount; ++h) ++incident[c.from_vertex(h)];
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

HalfedgeConnectivity HalfedgeConnectivity::from_twins(size_t vertex_count,
                                                      const std::vector<Triangle>& triangles,
                                                      std::vector<uint32_t> twins) {
  HalfedgeConnectivity c;
  c.triangles_ = &triangles;
  c.twin_ = std::move(twins);
  c.edge_of_.assign(c.twin_.size(), kInvalid);
  c.outgoing_.assign(vertex_count, kInvalid);
  c.index_edges_and_outgoing();
  return c;
}

void HalfedgeConnectivity::index_edges_and_outgoing() {
  const auto hcount = static_cast<uint32_t>(twin_.size());
  for (uint32_t h = 0; h < hcount; ++h) {
    if (edge_of_[h] == kInvalid) {
      const auto e = static_cast<uint32_t>(edge_halfedge_.size());
      edge_halfedge_.push_back(h);
      edge_of_[h] = e;
      if (twin_[h] != kInvalid) edge_of_[twin_[h]] = e;
    }
  }
  // Outgoing halfedge: prefer one on the boundary so that ccw rotation sees the whole fan.
  for (uint32_t h = 0; h < hcount; ++h) {
    const uint32_t v = from_vertex(h);
    if (outgoing_[v] == kInvalid || twin_[h] == kInvalid) outgoing_[v] = h;
  }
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
