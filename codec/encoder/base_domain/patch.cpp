#include "codec/encoder/base_domain/patch.h"

#include <algorithm>
#include <string>

#include "codec/common/halfedge.h"

namespace semiwave::base_domain {

namespace {

// Per-thread marks over a mesh's faces or vertices, all kNone between uses (each user resets
// what it set): these functions run once per tile, base edge and base face on meshes of 10^5
// faces, and hash maps of their ~10^3 elements (an allocation per insert) were most of their
// cost. Per thread: map_diamond_ahead calls them on the encoder's threads.
std::vector<uint32_t>& marks(int which, size_t size) {
  thread_local std::vector<uint32_t> m[2];
  if (m[which].size() < size) m[which].resize(size, kNone);
  return m[which];
}

}  // namespace

std::vector<uint32_t> collect_faces(const CutMesh& mesh, const FaceSet& set,
                                    const std::vector<uint32_t>& seeds, uint32_t crossable) {
  std::vector<uint32_t> faces;
  std::vector<uint32_t> stack;
  std::vector<uint32_t>& seen = marks(0, mesh.face_count());  // kNone: not seen
  for (uint32_t s : seeds) {
    if (s == kNone || !set.contains(mesh, s) || seen[s] != kNone) continue;
    seen[s] = 1;
    stack.push_back(s);
  }
  while (!stack.empty()) {
    const uint32_t f = stack.back();
    stack.pop_back();
    faces.push_back(f);
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t h = 3 * f + k;
      const uint32_t t = mesh.twin[h];
      if (t == kNone) continue;
      if (mesh.curve[h] != kNone && mesh.curve[h] != crossable) continue;
      const uint32_t g = t / 3;
      if (!set.contains(mesh, g) || seen[g] != kNone) continue;
      seen[g] = 1;
      stack.push_back(g);
    }
  }
  for (uint32_t f : faces) seen[f] = kNone;
  std::sort(faces.begin(), faces.end());
  return faces;
}

Result<Patch> make_patch(const CutMesh& mesh, std::vector<uint32_t> faces, const char* what) {
  Patch patch;
  patch.faces = std::move(faces);
  const auto fail = [what](const std::string& why) {
    return Status(StatusCode::kInternal, std::string(what) + " is not " + why);
  };
  std::vector<uint32_t>& local = marks(1, mesh.vertex_count());     // cut vertex -> local
  std::vector<uint32_t>& local_face = marks(0, mesh.face_count());  // cut face -> local
  patch.triangles.reserve(patch.faces.size());
  for (size_t i = 0; i < patch.faces.size(); ++i) {
    const uint32_t f = patch.faces[i];
    local_face[f] = static_cast<uint32_t>(i);
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = mesh.triangles[f][k];
      if (local[v] == kNone) {
        local[v] = static_cast<uint32_t>(patch.vertices.size());
        patch.vertices.push_back(v);
        patch.positions.push_back(mesh.positions[v]);
      }
      t[k] = local[v];
    }
    patch.triangles.push_back(t);
  }
  for (uint32_t v : patch.vertices) local[v] = kNone;
  // The patch's halfedges are the cut mesh's (3 i + k for patch face i): a twin is the cut
  // mesh's when its face is in the patch, else none. Taking them from the cut mesh instead of
  // matching vertex pairs (HalfedgeConnectivity::build) matters: patches are built for every
  // tile, diamond and region, several times per domain.
  const size_t hcount = 3 * patch.faces.size();
  patch.twins.assign(hcount, kNone);
  for (size_t i = 0; i < patch.faces.size(); ++i) {
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t t = mesh.twin[3 * patch.faces[i] + k];
      if (t != kNone && local_face[t / 3] != kNone) {
        patch.twins[3 * i + k] = 3 * local_face[t / 3] + t % 3;
      }
    }
  }
  for (uint32_t f : patch.faces) local_face[f] = kNone;
  for (const Triangle& t : patch.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      return fail("a manifold: a face repeats a vertex");
    }
  }
  const HalfedgeConnectivity adjacency =
      HalfedgeConnectivity::from_twins(patch.vertices.size(), patch.triangles, patch.twins);
  auto loops = adjacency.boundary_loops();
  const long euler = static_cast<long>(patch.vertices.size()) -
                     static_cast<long>(adjacency.edge_count()) +
                     static_cast<long>(patch.faces.size());
  if (loops.size() != 1 || euler != 1) {
    return fail("a disc (" + std::to_string(loops.size()) +
                " boundary loops, Euler characteristic " + std::to_string(euler) + ")");
  }
  // A vertex met twice on the boundary has faces in more than one fan.
  std::vector<uint8_t> on_loop(patch.vertices.size(), 0);
  for (uint32_t v : loops[0]) {
    if (on_loop[v]) return fail("a manifold: a vertex has faces in more than one fan");
    on_loop[v] = 1;
  }
  patch.loop = std::move(loops[0]);
  return patch;
}

std::vector<size_t> corner_positions(const Patch& patch, const std::vector<uint32_t>& corners) {
  std::vector<size_t> at(corners.size(), SIZE_MAX);
  for (size_t i = 0; i < patch.loop.size(); ++i) {
    const uint32_t v = patch.vertices[patch.loop[i]];
    for (size_t c = 0; c < corners.size(); ++c) {
      if (corners[c] != v) continue;
      if (at[c] != SIZE_MAX) return {};
      at[c] = i;
    }
  }
  for (size_t p : at) {
    if (p == SIZE_MAX) return {};
  }
  // Cyclic order: offsets from corner 0 strictly increasing.
  const size_t n = patch.loop.size();
  size_t last = 0;
  for (size_t c = 1; c < corners.size(); ++c) {
    const size_t offset = (at[c] + n - at[0]) % n;
    if (offset <= last) return {};
    last = offset;
  }
  return at;
}

std::vector<uint32_t> dividing_edges(const CutMesh& mesh, const Patch& patch,
                                     const std::vector<uint32_t>& corner_vertices) {
  const size_t n = patch.loop.size();
  std::vector<size_t> at = corner_positions(patch, corner_vertices);
  if (at.empty()) return {};
  // Cut vertex -> bit per polygon side (kNone: not on the loop); in_patch: 1 on patch faces.
  std::vector<uint32_t>& side_mask = marks(1, mesh.vertex_count());
  std::vector<uint32_t>& in_patch = marks(0, mesh.face_count());
  const size_t sides = corner_vertices.size();
  for (size_t s = 0; s < sides; ++s) {
    const size_t begin = at[s], end = at[(s + 1) % sides];
    for (size_t i = begin;; i = (i + 1) % n) {
      uint32_t& mask = side_mask[patch.vertices[patch.loop[i]]];
      mask = (mask == kNone ? 0 : mask) | 1u << s;
      if (i == end) break;
    }
  }
  for (uint32_t f : patch.faces) in_patch[f] = 1;
  std::vector<uint32_t> found;
  for (uint32_t f : patch.faces) {
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t h = 3 * f + k, t = mesh.twin[h];
      if (t == kNone || t < h || in_patch[t / 3] == kNone) continue;
      const uint32_t a = side_mask[mesh.from(h)], b = side_mask[mesh.to(h)];
      if (a == kNone || b == kNone) continue;
      if ((a & b) != 0) found.push_back(h);
    }
  }
  for (uint32_t f : patch.faces) in_patch[f] = kNone;
  for (uint32_t l : patch.loop) side_mask[patch.vertices[l]] = kNone;
  return found;
}

size_t split_dividing_edges(CutMesh& mesh, const Patch& patch,
                            const std::vector<uint32_t>& corner_vertices) {
  const std::vector<uint32_t> to_split = dividing_edges(mesh, patch, corner_vertices);
  // Each split only touches the two faces of its edge, which no other listed edge shares
  // halfedges with except through those faces: re-find each edge by its end vertices.
  std::vector<std::pair<uint32_t, uint32_t>> ends;
  for (uint32_t h : to_split) ends.emplace_back(mesh.from(h), mesh.to(h));
  size_t splits = 0;
  for (auto [a, b] : ends) {
    const uint32_t h = find_halfedge(mesh, a, b);
    if (h == kNone) continue;
    split_edge(mesh, h, 0.5);
    ++splits;
  }
  return splits;
}

namespace {

size_t count_bad_triangles(const Patch& patch, const std::vector<Vec2>& uv) {
  size_t bad = 0;
  for (const Triangle& t : patch.triangles) {
    const double area = cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]);
    if (!(area > 0)) ++bad;
  }
  return bad;
}

}  // namespace

Result<std::vector<Vec2>> map_patch(const Patch& patch, const std::vector<uint32_t>& corners,
                                    const std::vector<Vec2>& polygon,
                                    const PatchMapOptions& options, size_t* fallbacks) {
  param::FixedBoundary fixed;
  if (polygon.empty()) {
    fixed = param::map_boundary_to_circle(patch.positions, patch.loop);
  } else {
    std::vector<size_t> at = corner_positions(patch, corners);
    if (at.empty()) {
      return Status(StatusCode::kInternal, "patch corners missing or out of order on its boundary");
    }
    // Rotate the loop so that corner 0 comes first (map_boundary_to_polygon wants increasing
    // corner indices).
    const size_t n = patch.loop.size();
    std::vector<uint32_t> loop(n);
    for (size_t i = 0; i < n; ++i) loop[i] = patch.loop[(i + at[0]) % n];
    std::vector<size_t> corner_index(at.size());
    for (size_t c = 0; c < at.size(); ++c) corner_index[c] = (at[c] + n - at[0]) % n;
    fixed = param::map_boundary_to_polygon(patch.positions, loop, corner_index, polygon);
  }
  struct Attempt {
    param::Weights weights;
    param::Solver solver;
  };
  const Attempt attempts[] = {{options.weights, param::Solver::kBiCgStab},
                              {options.weights, param::Solver::kDirect},
                              {param::Weights::kMeanValue, param::Solver::kDirect}};
  if (patch.twins.size() != 3 * patch.triangles.size()) {
    return Status(StatusCode::kInvalidArgument, "map_patch: the patch is not make_patch's");
  }
  // One adjacency for every attempt, from the twins make_patch found.
  const HalfedgeConnectivity adjacency =
      HalfedgeConnectivity::from_twins(patch.vertices.size(), patch.triangles, patch.twins);
  Status last_error(StatusCode::kInternal, "patch map flips triangles with every weight tried");
  for (size_t i = 0; i < 3; ++i) {
    if (i == 2 && options.weights == param::Weights::kMeanValue) break;
    param::ParamOptions po;
    po.weights = attempts[i].weights;
    po.solver = attempts[i].solver;
    auto result = param::parameterize(patch.positions, adjacency, fixed, po);
    if (!result.is_ok()) {
      last_error = result.status();
      if (result.status().code() == StatusCode::kInvalidMesh) break;
    } else if (count_bad_triangles(patch, result.value().uv) == 0) {
      if (i > 0 && fallbacks != nullptr) ++*fallbacks;
      return std::move(result.value().uv);
    }
  }
  return last_error;
}

}  // namespace semiwave::base_domain
