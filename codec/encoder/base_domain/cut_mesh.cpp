#include "codec/encoder/base_domain/cut_mesh.h"

namespace semiwave::base_domain {

CutMesh make_cut_mesh(const TriMesh& mesh, const HalfedgeConnectivity& adjacency) {
  CutMesh cut;
  cut.positions = mesh.positions;
  cut.triangles = mesh.triangles;
  const size_t halfedges = 3 * mesh.triangles.size();
  cut.twin.resize(halfedges);
  for (uint32_t h = 0; h < halfedges; ++h) {
    const uint32_t t = adjacency.twin(h);
    cut.twin[h] = t == HalfedgeConnectivity::kInvalid ? kNone : t;
  }
  cut.curve.assign(halfedges, kNone);
  cut.input_face.resize(mesh.triangles.size());
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) cut.input_face[f] = f;
  cut.tile.assign(mesh.triangles.size(), kNone);
  cut.region.assign(mesh.triangles.size(), kNone);
  cut.vertex_halfedge.assign(mesh.positions.size(), kNone);
  for (uint32_t h = 0; h < halfedges; ++h) {
    const uint32_t v = cut.from(h);
    if (cut.vertex_halfedge[v] == kNone) cut.vertex_halfedge[v] = h;
  }
  return cut;
}

namespace {

uint32_t add_face(CutMesh& mesh, const Triangle& t, uint32_t copy_from) {
  const uint32_t g = static_cast<uint32_t>(mesh.triangles.size());
  mesh.triangles.push_back(t);
  for (int k = 0; k < 3; ++k) {
    mesh.twin.push_back(kNone);
    mesh.curve.push_back(kNone);
  }
  mesh.input_face.push_back(mesh.input_face[copy_from]);
  mesh.tile.push_back(mesh.tile[copy_from]);
  mesh.region.push_back(mesh.region[copy_from]);
  return g;
}

void link(CutMesh& mesh, uint32_t h, uint32_t t) {
  mesh.twin[h] = t;
  if (t != kNone) mesh.twin[t] = h;
}

}  // namespace

uint32_t split_edge(CutMesh& mesh, uint32_t h, double t, std::vector<Vec2>* uv) {
  const uint32_t a = mesh.from(h), b = mesh.to(h);
  const uint32_t m = static_cast<uint32_t>(mesh.positions.size());
  mesh.positions.push_back(mesh.positions[a] + t * (mesh.positions[b] - mesh.positions[a]));
  if (uv != nullptr) {
    if (uv->size() < m) uv->resize(m);
    const Vec2 ua = (*uv)[a], ub = (*uv)[b];
    uv->push_back(ua + t * (ub - ua));
  }
  mesh.vertex_halfedge.push_back(kNone);
  const uint32_t ht = mesh.twin[h];

  // Face f = (a, b, c) at h becomes (a, m, c); new face g = (m, b, c).
  const uint32_t f = h / 3, k = h % 3;
  const uint32_t c = mesh.triangles[f][(k + 2) % 3];
  const uint32_t f_bc = CutMesh::next(h), f_mc = f_bc;
  const uint32_t bc_twin = mesh.twin[f_bc], bc_curve = mesh.curve[f_bc];
  mesh.triangles[f][(k + 1) % 3] = m;
  const uint32_t g = add_face(mesh, {m, b, c}, f);
  link(mesh, 3 * g + 1, bc_twin);
  mesh.curve[3 * g + 1] = bc_curve;
  mesh.curve[f_mc] = kNone;
  link(mesh, 3 * g + 2, f_mc);
  mesh.curve[3 * g + 0] = mesh.curve[h];
  mesh.vertex_halfedge[a] = h;
  mesh.vertex_halfedge[b] = 3 * g + 1;
  mesh.vertex_halfedge[m] = 3 * g + 0;

  if (ht == kNone) {
    link(mesh, h, kNone);
    link(mesh, 3 * g + 0, kNone);
    return m;
  }
  // Twin face f2 = (b, a, d) at ht becomes (b, m, d); new face g2 = (m, a, d).
  const uint32_t f2 = ht / 3, k2 = ht % 3;
  const uint32_t d = mesh.triangles[f2][(k2 + 2) % 3];
  const uint32_t f2_ad = CutMesh::next(ht);
  const uint32_t ad_twin = mesh.twin[f2_ad], ad_curve = mesh.curve[f2_ad];
  mesh.triangles[f2][(k2 + 1) % 3] = m;
  const uint32_t g2 = add_face(mesh, {m, a, d}, f2);
  link(mesh, 3 * g2 + 1, ad_twin);
  mesh.curve[3 * g2 + 1] = ad_curve;
  mesh.curve[f2_ad] = kNone;
  link(mesh, 3 * g2 + 2, f2_ad);
  mesh.curve[3 * g2 + 0] = mesh.curve[ht];
  // a->m (h) pairs with m->a (g2, 0); m->b (g, 0) pairs with b->m (ht).
  link(mesh, h, 3 * g2 + 0);
  link(mesh, 3 * g + 0, ht);
  (void)d;
  return m;
}

std::vector<uint32_t> outgoing_halfedges(const CutMesh& mesh, uint32_t v) {
  std::vector<uint32_t> result;
  const uint32_t start = mesh.vertex_halfedge[v];
  if (start == kNone) return result;
  // Rotate clockwise to the first face after a boundary (or all the way round).
  uint32_t h = start;
  for (size_t guard = 0; guard < 100000; ++guard) {
    const uint32_t t = mesh.twin[h];
    if (t == kNone) break;
    const uint32_t cw = CutMesh::next(t);
    if (cw == start) break;
    h = cw;
  }
  const uint32_t first = h;
  for (size_t guard = 0; guard < 100000; ++guard) {
    result.push_back(h);
    const uint32_t t = mesh.twin[CutMesh::prev(h)];
    if (t == kNone || t == first) break;
    h = t;
  }
  return result;
}

}  // namespace semiwave::base_domain
