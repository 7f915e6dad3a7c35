// The overlay machinery on procedural meshes: edge splits keep a valid, consistently twinned
// mesh on the same surface, and straight segments become chains of edges along the line.
#include "codec/encoder/base_domain/cut_mesh.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "codec/common/halfedge.h"
#include "codec/encoder/base_domain/patch.h"
#include "codec/encoder/base_domain/segment_insertion.h"
#include "tests/support/procedural_meshes.h"

namespace semiwave::base_domain {
namespace {

CutMesh planar_cut_mesh(int n, double jitter, std::vector<Vec2>* uv) {
  const TriMesh grid = test::planar_grid(n, n, jitter, 7);
  auto adjacency = HalfedgeConnectivity::build(grid.vertex_count(), grid.triangles);
  REQUIRE(adjacency.is_ok());
  CutMesh mesh = make_cut_mesh(grid, adjacency.value());
  mesh.tile.assign(mesh.face_count(), 0);
  uv->clear();
  for (const Vec3& p : grid.positions) uv->push_back({p.x, p.y});
  return mesh;
}

// Twins agree with a fresh HalfedgeConnectivity, faces are ccw with positive area.
void require_consistent(const CutMesh& mesh) {
  auto fresh = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
  REQUIRE(fresh.is_ok());
  for (uint32_t h = 0; h < 3 * mesh.face_count(); ++h) {
    const uint32_t t = fresh.value().twin(h);
    REQUIRE(mesh.twin[h] == (t == HalfedgeConnectivity::kInvalid ? kNone : t));
  }
  double area = 0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 n = cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                         mesh.positions[t[2]] - mesh.positions[t[0]]);
    REQUIRE(n.z > 0);
    area += 0.5 * n.z;
  }
  REQUIRE(area == Approx(1.0).epsilon(1e-12));
}

// Twins agree with a fresh HalfedgeConnectivity and every face is ccw in uv.
void require_consistent_planar(const CutMesh& mesh, const std::vector<Vec2>& uv) {
  auto fresh = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
  REQUIRE(fresh.is_ok());
  for (uint32_t h = 0; h < 3 * mesh.face_count(); ++h) {
    const uint32_t t = fresh.value().twin(h);
    REQUIRE(mesh.twin[h] == (t == HalfedgeConnectivity::kInvalid ? kNone : t));
  }
  for (const Triangle& t : mesh.triangles) {
    REQUIRE(cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]) > 0);
  }
}

// The vertex nearest to (x, y).
uint32_t vertex_at(const std::vector<Vec2>& uv, double x, double y) {
  uint32_t best = 0;
  for (uint32_t v = 1; v < uv.size(); ++v) {
    if (norm(uv[v] - Vec2{x, y}) < norm(uv[best] - Vec2{x, y})) best = v;
  }
  return best;
}

TEST_CASE("split_edge keeps twins, labels and area", "[base_domain][cut_mesh]") {
  std::vector<Vec2> uv;
  CutMesh mesh = planar_cut_mesh(4, 0.0, &uv);
  mesh.curve[0] = 7;
  mesh.curve[mesh.twin[0] == kNone ? 0 : mesh.twin[0]] = 7;
  const uint32_t m = split_edge(mesh, 0, 0.25, &uv);
  REQUIRE(m == uv.size() - 1);
  require_consistent(mesh);
  // The two halves of the marked edge stay marked.
  size_t marked = 0;
  for (uint32_t c : mesh.curve) marked += c == 7;
  REQUIRE(marked >= 2);
  // Split a boundary edge too.
  uint32_t boundary = kNone;
  for (uint32_t h = 0; h < mesh.twin.size(); ++h) {
    if (mesh.twin[h] == kNone) boundary = h;
  }
  REQUIRE(boundary != kNone);
  split_edge(mesh, boundary, 0.5, &uv);
  require_consistent(mesh);
  for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    REQUIRE(mesh.positions[v].x == Approx(uv[v].x).margin(1e-15));
    REQUIRE(mesh.positions[v].y == Approx(uv[v].y).margin(1e-15));
    REQUIRE(!outgoing_halfedges(mesh, v).empty());
    for (uint32_t h : outgoing_halfedges(mesh, v)) REQUIRE(mesh.from(h) == v);
  }
}

TEST_CASE("segments become edge chains along the line, fanning out without crossing",
          "[base_domain][segment]") {
  std::vector<Vec2> uv;
  CutMesh mesh = planar_cut_mesh(12, 0.3, &uv);
  const uint32_t centre = vertex_at(uv, 0.5, 0.5);
  FaceSet all{&CutMesh::tile, 0, kNone};
  std::vector<uint8_t> locked(mesh.vertex_count(), 0);
  const std::vector<std::pair<double, double>> targets = {{1, 0},   {1, 1},   {0, 1},    {0, 0},
                                                          {0.5, 1}, {1, 0.5}, {0, 0.25}, {0.25, 0}};
  for (size_t k = 0; k < targets.size(); ++k) {
    const uint32_t target = vertex_at(uv, targets[k].first, targets[k].second);
    std::vector<uint32_t> path;
    SegmentOptions options;
    Status s = insert_segment(mesh, uv, centre, target, all, options, locked, &path);
    REQUIRE(s.is_ok());
    REQUIRE(path.front() == centre);
    REQUIRE(path.back() == target);
    REQUIRE(mark_path(mesh, path, static_cast<uint32_t>(k)).is_ok());
    const Vec2 a = uv[centre], d = uv[target] - a;
    for (uint32_t v : path) {
      const double off = std::abs(cross(d, uv[v] - a)) / norm(d);
      REQUIRE(off < 0.02 * 0.2);  // snapping moves crossings by at most 2% of an edge
    }
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const uint32_t h = find_halfedge(mesh, path[i], path[i + 1]);
      REQUIRE(h != kNone);
      REQUIRE(mesh.curve[h] == k);
    }
  }
  require_consistent(mesh);
  // Each curve ends at the centre: no vertex other than the centre lies on two curves.
  std::vector<uint32_t> curve_of(mesh.vertex_count(), kNone);
  for (uint32_t h = 0; h < mesh.curve.size(); ++h) {
    if (mesh.curve[h] == kNone) continue;
    for (uint32_t v : {mesh.from(h), mesh.to(h)}) {
      if (v == centre) continue;
      REQUIRE((curve_of[v] == kNone || curve_of[v] == mesh.curve[h]));
      curve_of[v] = mesh.curve[h];
    }
  }
}

TEST_CASE("a segment may not cross a curve it does not replace", "[base_domain][segment]") {
  std::vector<Vec2> uv;
  CutMesh mesh = planar_cut_mesh(8, 0.0, &uv);
  FaceSet all{&CutMesh::tile, 0, kNone};
  std::vector<uint8_t> locked(mesh.vertex_count(), 0);
  std::vector<uint32_t> path;
  SegmentOptions options;
  REQUIRE(insert_segment(mesh, uv, vertex_at(uv, 0, 0.5), vertex_at(uv, 1, 0.5), all, options,
                         locked, &path)
              .is_ok());
  REQUIRE(mark_path(mesh, path, 1).is_ok());
  const uint32_t a = vertex_at(uv, 0.25, 0), b = vertex_at(uv, 0.75, 1);
  Status blocked = insert_segment(mesh, uv, a, b, all, options, locked, &path);
  REQUIRE(!blocked.is_ok());
  REQUIRE(blocked.message().find("cross curve 1") != std::string::npos);
  require_consistent(mesh);
  // As when straightening: the curve being replaced is crossable and its vertices are free.
  options.crossable_curve = 1;
  locked.assign(mesh.vertex_count(), 0);
  Status crossed = insert_segment(mesh, uv, a, b, all, options, locked, &path);
  INFO(crossed.message());
  REQUIRE(crossed.is_ok());
  require_consistent(mesh);
}

// A walk that snapped to a vertex beside the line goes on from where the line crossed, not from
// that vertex's projection onto the line: here the line leaves the star of the snapped vertex `a`
// (through the sliver a, b, e) before reaching a's projection, as on diplodocus.off (the walk
// was "lost at vertex").
TEST_CASE("a walk goes on from a vertex it snapped to whose star ends before its projection",
          "[base_domain][segment]") {
  TriMesh plane;
  //                O         a              b              e             T       top     bottom
  plane.positions = {{-1, 0, 0}, {0, 0.001, 0}, {-0.01, -0.5, 0}, {0.01, 0.501, 0},
                     {1, 0, 0},  {0, 1, 0},     {0, -1, 0}};
  plane.triangles = {{0, 2, 1}, {1, 2, 3}, {0, 1, 5}, {1, 3, 5},
                     {3, 4, 5}, {2, 4, 3}, {2, 6, 4}, {0, 6, 2}};
  auto adjacency = HalfedgeConnectivity::build(plane.vertex_count(), plane.triangles);
  REQUIRE(adjacency.is_ok());
  CutMesh mesh = make_cut_mesh(plane, adjacency.value());
  mesh.tile.assign(mesh.face_count(), 0);
  std::vector<Vec2> uv;
  for (const Vec3& p : plane.positions) uv.push_back({p.x, p.y});
  FaceSet all{&CutMesh::tile, 0, kNone};
  std::vector<uint8_t> locked(mesh.vertex_count(), 0);
  std::vector<uint32_t> path;
  Status s = insert_segment(mesh, uv, 0, 4, all, SegmentOptions{}, locked, &path);
  INFO(s.message());
  REQUIRE(s.is_ok());
  // O, then a (snapped to: the line crosses a-b 0.2% of its length from a), then the crossing
  // of the sliver's edge b-e, then T.
  REQUIRE(path.size() == 4);
  REQUIRE(path[1] == 1);
  REQUIRE(uv[path[2]].y == Approx(0.0).margin(1e-12));
  REQUIRE(path.back() == 4);
  REQUIRE(mark_path(mesh, path, 0).is_ok());
  require_consistent_planar(mesh, uv);
}

// Two segments from one vertex at a small angle (as two curves from a site whose chain points
// lie in nearly the same direction): the first must not snap to a vertex on the second one's
// side, or its path would cross the second segment ("would cross curve", as on the subdivided
// femur, cheese and turbine). With the fan given, each path keeps to its own cone.
TEST_CASE("a fan of nearly collinear segments from one vertex does not cross itself",
          "[base_domain][segment]") {
  std::vector<Vec2> uv;
  CutMesh mesh = planar_cut_mesh(8, 0.0, &uv);
  const uint32_t centre = vertex_at(uv, 0.25, 0.5);
  const uint32_t beside = vertex_at(uv, 0.5, 0.5);  // moved just above the first segment
  const uint32_t target1 = vertex_at(uv, 1, 0.5);
  const uint32_t target2 = vertex_at(uv, 1, 0.625);  // moved to just above target1
  uv[beside].y = 0.502;
  uv[target2].y = 0.504;
  FaceSet all{&CutMesh::tile, 0, kNone};
  std::vector<uint8_t> locked(mesh.vertex_count(), 0);
  const uint32_t targets[2] = {target1, target2};
  std::vector<Vec2> directions;
  for (uint32_t t : targets) directions.push_back(uv[t] - uv[centre]);
  std::vector<uint32_t> paths[2];
  for (uint32_t k = 0; k < 2; ++k) {
    SegmentOptions options;
    options.fan = {directions[1 - k]};
    Status s = insert_segment(mesh, uv, centre, targets[k], all, options, locked, &paths[k]);
    INFO("segment " << k << ": " << s.message());
    REQUIRE(s.is_ok());
    REQUIRE(paths[k].back() == targets[k]);
    REQUIRE(mark_path(mesh, paths[k], k).is_ok());
  }
  // The first path did not snap to `beside` (on the second's side): it stays on its line.
  REQUIRE(std::find(paths[0].begin(), paths[0].end(), beside) == paths[0].end());
  for (uint32_t v : paths[0]) {
    REQUIRE(std::abs(uv[v].y - 0.5) < 1e-12);
  }
  require_consistent_planar(mesh, uv);
}

TEST_CASE("dividing edges are found without touching the mesh, then split",
          "[base_domain][patch]") {
  std::vector<Vec2> uv;
  CutMesh mesh = planar_cut_mesh(4, 0.0, &uv);
  const FaceSet all{&CutMesh::tile, 0, kNone};
  auto patch = make_patch(mesh, collect_faces(mesh, all, {0}), "the grid");
  REQUIRE(patch.is_ok());
  REQUIRE(patch.value().faces.size() == mesh.face_count());
  REQUIRE(patch.value().vertices.size() == mesh.vertex_count());
  // Corners at the sides' midpoints: the diagonals cutting off the square's corners (1, 0) and
  // (0, 1) join two vertices of one side of the polygon.
  const std::vector<uint32_t> corners = {vertex_at(uv, 0.5, 0), vertex_at(uv, 1, 0.5),
                                         vertex_at(uv, 0.5, 1), vertex_at(uv, 0, 0.5)};
  const size_t faces = mesh.face_count();
  REQUIRE(dividing_edges(mesh, patch.value(), corners).size() == 2);
  REQUIRE(mesh.face_count() == faces);
  REQUIRE(split_dividing_edges(mesh, patch.value(), corners) == 2);
  require_consistent(mesh);
  auto split = make_patch(mesh, collect_faces(mesh, all, {0}), "the split grid");
  REQUIRE(split.is_ok());
  REQUIRE(split.value().faces.size() == mesh.face_count());
  REQUIRE(dividing_edges(mesh, split.value(), corners).empty());
}

// make_patch traces the boundary itself: it must give HalfedgeConnectivity's loop (same start,
// same order) on discs, and refuse what is not one.
TEST_CASE("patches have HalfedgeConnectivity's boundary loop and refuse non-discs",
          "[base_domain][patch]") {
  std::vector<Vec2> uv;
  CutMesh mesh = planar_cut_mesh(6, 0.2, &uv);
  // Faces by grid cell (planar_grid: two faces per cell, row by row; the cut mesh keeps them).
  const auto cell_of = [](uint32_t f) {
    return std::array<int, 2>{static_cast<int>(f / 2 % 6), static_cast<int>(f / 2 / 6)};
  };
  const auto faces_where = [&](auto keep) {
    std::vector<uint32_t> faces;
    for (uint32_t f = 0; f < mesh.face_count(); ++f) {
      if (keep(cell_of(f))) faces.push_back(f);
    }
    return faces;
  };
  const auto same_as_halfedges = [&](const std::vector<uint32_t>& faces) {
    auto patch = make_patch(mesh, faces, "a test patch");
    REQUIRE(patch.is_ok());
    auto adjacency =
        HalfedgeConnectivity::build(patch.value().vertices.size(), patch.value().triangles);
    REQUIRE(adjacency.is_ok());
    const auto loops = adjacency.value().boundary_loops();
    REQUIRE(loops.size() == 1);
    CHECK(patch.value().loop == loops[0]);
  };
  same_as_halfedges(faces_where([](std::array<int, 2>) { return true; }));
  same_as_halfedges(faces_where([](std::array<int, 2> c) { return c[0] <= 3 && c[1] >= 1; }));
  // An L shape: a concave corner on the boundary.
  same_as_halfedges(faces_where([](std::array<int, 2> c) { return c[0] <= 1 || c[1] <= 1; }));
  // A ring: two boundary loops.
  auto ring = make_patch(mesh, faces_where([](std::array<int, 2> c) {
                           return !(c[0] >= 2 && c[0] <= 3 && c[1] >= 2 && c[1] <= 3);
                         }),
                         "a ring");
  CHECK(ring.status().code() == StatusCode::kInternal);
  // Two blocks touching at one corner vertex: one loop through that vertex twice.
  auto bowtie = make_patch(mesh, faces_where([](std::array<int, 2> c) {
                             return (c[0] <= 1 && c[1] <= 1) ||
                                    (c[0] >= 2 && c[0] <= 3 && c[1] >= 2 && c[1] <= 3);
                           }),
                           "a bowtie");
  CHECK(bowtie.status().code() == StatusCode::kInternal);
  // Two separate blocks.
  auto apart = make_patch(mesh, faces_where([](std::array<int, 2> c) {
                            return (c[0] == 0 && c[1] == 0) || (c[0] == 5 && c[1] == 5);
                          }),
                          "two blocks");
  CHECK(apart.status().code() == StatusCode::kInternal);
}

}  // namespace
}  // namespace semiwave::base_domain
