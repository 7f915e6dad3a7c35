#include "codec/encoder/mesh/separate_boundary_loops.h"

#include <vector>

#include "codec/common/halfedge.h"

namespace semiwave {

Result<TriMesh> separate_boundary_loops(const TriMesh& mesh, size_t* split_edges) {
  constexpr uint32_t kNone = HalfedgeConnectivity::kInvalid;
  TriMesh out = mesh;
  size_t total = 0;
  // Each pass splits edges whose faces no other split of the pass touches; a split never makes a
  // new offending edge (the midpoint is interior), so passes only finish what faces shared.
  for (;;) {
    Result<HalfedgeConnectivity> built =
        HalfedgeConnectivity::build(out.vertex_count(), out.triangles);
    if (!built.is_ok()) return built.status();
    const HalfedgeConnectivity& he = built.value();
    std::vector<uint32_t> loop_of(out.vertex_count(), kNone);
    const std::vector<std::vector<uint32_t>> loops = he.boundary_loops();
    for (uint32_t l = 0; l < loops.size(); ++l) {
      for (uint32_t v : loops[l]) loop_of[v] = l;
    }
    std::vector<uint8_t> touched(out.face_count(), 0);
    std::vector<Triangle> appended;
    size_t splits = 0;
    for (uint32_t e = 0; e < he.edge_count(); ++e) {
      if (he.is_boundary_edge(e)) continue;
      const uint32_t h = he.edge_halfedge(e), t = he.twin(h);
      // A face split this pass is rewritten in place (and `he` reads out.triangles), so its
      // corners may hold the new midpoint: skip it before reading any of its vertices.
      const uint32_t f = h / 3, g = t / 3;
      if (touched[f] || touched[g]) continue;
      const uint32_t u = he.from_vertex(h), w = he.to_vertex(h);
      if (loop_of[u] == kNone || loop_of[w] == kNone || loop_of[u] == loop_of[w]) continue;
      touched[f] = touched[g] = 1;
      const auto m = static_cast<uint32_t>(out.positions.size());
      out.positions.push_back(0.5 * (out.positions[u] + out.positions[w]));
      // f = (u, w, x) becomes (u, m, x) + (m, w, x); g = (w, u, y) becomes (w, m, y) + (m, u, y).
      const uint32_t x = he.to_vertex(HalfedgeConnectivity::next(h));
      const uint32_t y = he.to_vertex(HalfedgeConnectivity::next(t));
      out.triangles[f] = {u, m, x};
      appended.push_back({m, w, x});
      out.triangles[g] = {w, m, y};
      appended.push_back({m, u, y});
      ++splits;
    }
    if (splits == 0) break;
    out.triangles.insert(out.triangles.end(), appended.begin(), appended.end());
    total += splits;
  }
  if (split_edges) *split_edges = total;
  return out;
}

}  // namespace semiwave
