#include "codec/encoder/tiling/voronoi_tiling.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>

#include "codec/encoder/mesh/separate_boundary_loops.h"
#include "codec/encoder/tiling/surface_topology.h"
#include "tests/codec/encoder/tiling/tiling_fixture.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

using test::tiled_real_mesh;

// The properties every final tiling must have, checked on one mesh.
void require_valid_tiling(const TriMesh& mesh, const HalfedgeConnectivity& adjacency,
                          const Tiling& tiling) {
  const Status conditions = check_eck_conditions(mesh, adjacency, tiling);
  INFO(conditions.to_string());
  REQUIRE(conditions.is_ok());
  REQUIRE(tiling.face_tile.size() == mesh.face_count());
  for (uint32_t t : tiling.face_tile) REQUIRE(t < tiling.sites.size());

  const SurfaceTopology input = surface_topology(adjacency, mesh.triangles);
  Result<SurfaceTopology> base = surface_topology(tiling.sites.size(), tiling.base_triangles);
  INFO(base.status().to_string());
  REQUIRE(base.is_ok());
  CHECK(base.value().genus == input.genus);
  CHECK(base.value().boundary_loops == input.boundary_loops);
  CHECK(base.value().components == input.components);
  CHECK(base.value().euler == input.euler);
  // Every site is a base vertex (no isolated base vertex).
  std::vector<uint8_t> used(tiling.sites.size(), 0);
  for (const Triangle& b : tiling.base_triangles) {
    for (uint32_t t : b) used[t] = 1;
  }
  CHECK(std::count(used.begin(), used.end(), 0) == 0);
  // Sites of tiles on an input boundary are boundary vertices, and only those.
  std::vector<uint8_t> on_boundary(tiling.sites.size(), 0);
  for (uint32_t h = 0; h < adjacency.halfedge_count(); ++h) {
    if (adjacency.is_boundary_halfedge(h)) on_boundary[tiling.face_tile[h / 3]] = 1;
  }
  for (uint32_t t = 0; t < tiling.sites.size(); ++t) {
    CHECK(static_cast<bool>(on_boundary[t]) == adjacency.is_boundary_vertex(tiling.sites[t]));
  }
  // A tile away from the boundary has its site inside whenever it has an interior vertex.
  auto inside = [&](uint32_t v, uint32_t t) {
    const std::vector<uint32_t> fan = adjacency.outgoing_halfedges(v);
    return !fan.empty() && !adjacency.is_boundary_vertex(v) &&
           std::all_of(fan.begin(), fan.end(),
                       [&](uint32_t h) { return tiling.face_tile[h / 3] == t; });
  };
  std::vector<uint8_t> has_inner_vertex(tiling.sites.size(), 0);
  for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const uint32_t h = adjacency.outgoing(v);
    if (h != HalfedgeConnectivity::kInvalid && inside(v, tiling.face_tile[h / 3])) {
      has_inner_vertex[tiling.face_tile[h / 3]] = 1;
    }
  }
  for (uint32_t t = 0; t < tiling.sites.size(); ++t) {
    if (!on_boundary[t] && has_inner_vertex[t]) CHECK(inside(tiling.sites[t], t));
  }
}

void summary(const test::TiledMesh& m) {
  Result<SurfaceTopology> base = surface_topology(m.tiling.sites.size(), m.tiling.base_triangles);
  const SurfaceTopology input = surface_topology(m.adjacency, m.mesh.triangles);
  std::printf(
      "tiling %-22s vertices %6zu  sites %4zu  base faces %4zu  genus %lld/%lld  loops %u/%u  "
      "components %u/%u  %.3f s (cpu %.3f s)\n",
      m.name.c_str(), m.mesh.vertex_count(), m.tiling.sites.size(), m.tiling.base_triangles.size(),
      static_cast<long long>(input.genus),
      static_cast<long long>(base.is_ok() ? base.value().genus : -1), input.boundary_loops,
      base.is_ok() ? base.value().boundary_loops : 0, input.components,
      base.is_ok() ? base.value().components : 0, m.seconds, m.cpu_seconds);
}

TEST_CASE("Voronoi tiling of the real meshes satisfies Eck's conditions and keeps the topology",
          "[tiling][real]") {
  const char* names[] = {"bunny00.off", "fandisk.off",  "elephant.off",
                         "knot1.off",   "mushroom.off", "ChineseDragon-10kv.off",
                         "bones.off",   "camel.off",    "cow.off"};
  for (const char* name : names) {
    SECTION(name) {
      const test::TiledMesh& m = tiled_real_mesh(name);
      summary(m);
      require_valid_tiling(m.mesh, m.adjacency, m.tiling);
      // Automatic size: a few hundred base faces, tiles of a reasonable size.
      CHECK(m.tiling.base_triangles.size() >= 8);
      CHECK(m.tiling.base_triangles.size() <= 600);
      CHECK(m.mesh.face_count() / m.tiling.sites.size() >= 20);
    }
  }
}

TEST_CASE("Known topologies come out right", "[tiling][real]") {
  CHECK(surface_topology(tiled_real_mesh("elephant.off").tiling.sites.size(),
                         tiled_real_mesh("elephant.off").tiling.base_triangles)
            .value()
            .genus == 3);
  CHECK(surface_topology(tiled_real_mesh("knot1.off").tiling.sites.size(),
                         tiled_real_mesh("knot1.off").tiling.base_triangles)
            .value()
            .genus == 1);
  CHECK(surface_topology(tiled_real_mesh("bones.off").tiling.sites.size(),
                         tiled_real_mesh("bones.off").tiling.base_triangles)
            .value()
            .components == 26);
  CHECK(surface_topology(tiled_real_mesh("ChineseDragon-10kv.off").tiling.sites.size(),
                         tiled_real_mesh("ChineseDragon-10kv.off").tiling.base_triangles)
            .value()
            .boundary_loops == 2);
  // The automatic size for a bunny-sized scan is the seed paper's ~250 base triangles.
  const size_t bunny_faces = tiled_real_mesh("bunny00.off").tiling.base_triangles.size();
  CHECK(bunny_faces >= 170);
  CHECK(bunny_faces <= 375);
}

TEST_CASE("target_base_faces controls the base size on the bunny", "[tiling][real]") {
  const test::TiledMesh& bunny = tiled_real_mesh("bunny00.off");
  for (int target : {100, 400}) {
    TilingOptions options;
    options.target_base_faces = target;
    Result<Tiling> tiling = build_voronoi_tiling(bunny.mesh, bunny.adjacency, options);
    REQUIRE(tiling.is_ok());
    require_valid_tiling(bunny.mesh, bunny.adjacency, tiling.value());
    const double faces = static_cast<double>(tiling.value().base_triangles.size());
    std::printf("tiling bunny00.off target %d: %zu sites, %.0f base faces\n", target,
                tiling.value().sites.size(), faces);
    CHECK(faces >= target / 1.5);
    CHECK(faces <= target * 1.5);
  }
}

TEST_CASE("Sites sit on the CAD corners of fandisk", "[tiling][real]") {
  const test::TiledMesh& m = tiled_real_mesh("fandisk.off");
  // Corners: interior vertices with three or more creases (normals > 60 degrees apart).
  std::vector<int> creases(m.mesh.vertex_count(), 0);
  for (uint32_t h = 0; h < m.adjacency.halfedge_count(); ++h) {
    const uint32_t twin = m.adjacency.twin(h);
    if (twin == HalfedgeConnectivity::kInvalid || twin < h) continue;
    const Vec3 a = normalized(triangle_normal_unnormalized(m.mesh, m.mesh.triangles[h / 3]));
    const Vec3 b = normalized(triangle_normal_unnormalized(m.mesh, m.mesh.triangles[twin / 3]));
    if (dot(a, b) < 0.5) {
      ++creases[m.adjacency.from_vertex(h)];
      ++creases[m.adjacency.to_vertex(h)];
    }
  }
  const std::set<uint32_t> sites(m.tiling.sites.begin(), m.tiling.sites.end());
  int corners = 0, corner_sites = 0;
  for (uint32_t v = 0; v < m.mesh.vertex_count(); ++v) {
    if (creases[v] < 3) continue;
    ++corners;
    corner_sites += static_cast<int>(sites.count(v));
  }
  INFO(corner_sites << " of " << corners << " corners are sites");
  REQUIRE(corners >= 10);
  CHECK(4 * corner_sites >= 3 * corners);
}

TEST_CASE("Relaxation moves sites toward the centres of their tiles", "[tiling][real]") {
  const test::TiledMesh& cow = tiled_real_mesh("cow.off");
  // Mean distance from each site to its tile's area-weighted centroid, relative to tile size.
  auto off_centre = [&](const Tiling& tiling) {
    const size_t nt = tiling.sites.size();
    std::vector<Vec3> weighted(nt);
    std::vector<double> area(nt, 0.0);
    for (uint32_t f = 0; f < cow.mesh.face_count(); ++f) {
      const Triangle& t = cow.mesh.triangles[f];
      const double a = triangle_area(cow.mesh, t);
      const Vec3 c = (1.0 / 3) * (cow.mesh.positions[t[0]] + cow.mesh.positions[t[1]] +
                                  cow.mesh.positions[t[2]]);
      weighted[tiling.face_tile[f]] += a * c;
      area[tiling.face_tile[f]] += a;
    }
    double sum = 0;
    for (size_t t = 0; t < nt; ++t) {
      sum += distance(cow.mesh.positions[tiling.sites[t]], (1.0 / area[t]) * weighted[t]) /
             std::sqrt(area[t]);
    }
    return sum / static_cast<double>(nt);
  };
  TilingOptions none;
  none.relaxation_rounds = 0;
  Result<Tiling> unrelaxed = build_voronoi_tiling(cow.mesh, cow.adjacency, none);
  REQUIRE(unrelaxed.is_ok());
  require_valid_tiling(cow.mesh, cow.adjacency, unrelaxed.value());
  const double before = off_centre(unrelaxed.value());
  const double after = off_centre(cow.tiling);
  INFO("site-to-centroid distance / sqrt(tile area): unrelaxed " << before << ", relaxed "
                                                                 << after);
  CHECK(after < before);
}

TEST_CASE("Other seeds give other valid tilings", "[tiling][real]") {
  const test::TiledMesh& knot = tiled_real_mesh("knot1.off");
  for (uint32_t seed : {2u, 3u}) {
    TilingOptions options;
    options.seed = seed;
    Result<Tiling> tiling = build_voronoi_tiling(knot.mesh, knot.adjacency, options);
    REQUIRE(tiling.is_ok());
    require_valid_tiling(knot.mesh, knot.adjacency, tiling.value());
    CHECK(tiling.value().sites != knot.tiling.sites);
  }
}

TEST_CASE("Unreferenced vertices are ignored", "[tiling]") {
  TriMesh mesh = test::icosphere(3);
  mesh.positions.push_back({5, 5, 5});
  mesh.positions.insert(mesh.positions.begin(), {7, 7, 7});
  for (Triangle& t : mesh.triangles) {
    for (uint32_t& v : t) ++v;
  }
  auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
  REQUIRE(adjacency.is_ok());
  Result<Tiling> tiling = build_voronoi_tiling(mesh, adjacency.value(), TilingOptions{});
  REQUIRE(tiling.is_ok());
  require_valid_tiling(mesh, adjacency.value(), tiling.value());
  const std::vector<uint32_t> vt = vertex_tiles(mesh, adjacency.value(), tiling.value());
  CHECK(vt.front() == HalfedgeConnectivity::kInvalid);
  CHECK(vt.back() == HalfedgeConnectivity::kInvalid);
}

TEST_CASE("Tiling is deterministic for given options", "[tiling][real]") {
  const test::TiledMesh& mushroom = tiled_real_mesh("mushroom.off");
  Result<Tiling> again = build_voronoi_tiling(mushroom.mesh, mushroom.adjacency, TilingOptions{});
  REQUIRE(again.is_ok());
  CHECK(again.value().sites == mushroom.tiling.sites);
  CHECK(again.value().face_tile == mushroom.tiling.face_tile);
  CHECK(again.value().base_triangles == mushroom.tiling.base_triangles);
}

// A planar grid with `holes` one-triangle holes, each at least `gap` edges away from the outer
// boundary and from the other holes (gap 1: a hole next to the outer boundary).
TriMesh grid_with_holes(int n, int holes, int gap) {
  const TriMesh grid = test::planar_grid(n, n, 0.1, 3);
  auto adjacency = HalfedgeConnectivity::build(grid.vertex_count(), grid.triangles);
  REQUIRE(adjacency.is_ok());
  // Ring distance of every vertex from the boundary and from the holes made so far.
  std::vector<int> reach(grid.vertex_count(), 1 << 20);
  auto spread = [&](std::vector<uint32_t> front) {
    for (uint32_t v : front) reach[v] = 0;
    for (int d = 1; d <= gap && !front.empty(); ++d) {
      std::vector<uint32_t> next;
      for (uint32_t v : front) {
        for (uint32_t w : adjacency.value().one_ring(v)) {
          if (reach[w] > d) {
            reach[w] = d;
            next.push_back(w);
          }
        }
      }
      front = std::move(next);
    }
  };
  std::vector<uint32_t> boundary;
  for (uint32_t v = 0; v < grid.vertex_count(); ++v) {
    if (adjacency.value().is_boundary_vertex(v)) boundary.push_back(v);
  }
  spread(boundary);
  std::vector<uint8_t> removed(grid.face_count(), 0);
  int made = 0;
  for (uint32_t k = 0; k < grid.face_count() && made < holes; ++k) {
    const uint32_t f = (k * 7919u) % static_cast<uint32_t>(grid.face_count());
    const Triangle& t = grid.triangles[f];
    if (reach[t[0]] < gap || reach[t[1]] < gap || reach[t[2]] < gap) continue;
    removed[f] = 1;
    ++made;
    spread({t[0], t[1], t[2]});
  }
  REQUIRE(made == holes);
  TriMesh out;
  out.positions = grid.positions;
  for (uint32_t f = 0; f < grid.face_count(); ++f) {
    if (!removed[f]) out.triangles.push_back(grid.triangles[f]);
  }
  return out;
}

TEST_CASE("Procedural meshes: sphere, torus, open grid", "[tiling]") {
  const TriMesh meshes[] = {test::icosphere(3), test::torus(48, 16), test::planar_grid(30, 30, 0.2),
                            grid_with_holes(50, 20, 2), test::planar_grid(60, 3)};
  const int64_t genus[] = {0, 1, 0, 0, 0};
  const uint32_t loops[] = {0, 0, 1, 21, 1};
  for (int i = 0; i < 5; ++i) {
    const TriMesh& mesh = meshes[i];
    auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
    REQUIRE(adjacency.is_ok());
    Result<Tiling> tiling = build_voronoi_tiling(mesh, adjacency.value(), TilingOptions{});
    INFO("mesh " << i << ": " << tiling.status().to_string());
    REQUIRE(tiling.is_ok());
    require_valid_tiling(mesh, adjacency.value(), tiling.value());
    const SurfaceTopology base =
        surface_topology(tiling.value().sites.size(), tiling.value().base_triangles).value();
    CHECK(base.genus == genus[i]);
    CHECK(base.boundary_loops == loops[i]);
  }
}

TEST_CASE("The checker rejects broken tilings", "[tiling][real]") {
  const test::TiledMesh& m = tiled_real_mesh("mushroom.off");
  REQUIRE(check_eck_conditions(m.mesh, m.adjacency, m.tiling).is_ok());

  SECTION("a face relabelled into a far tile") {
    Tiling broken = m.tiling;
    // A face whose three neighbours are all in its own tile, handed to a tile far away.
    for (uint32_t f = 0; f < m.mesh.face_count(); ++f) {
      bool inner = true;
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t twin = m.adjacency.twin(3 * f + k);
        inner = inner && twin != HalfedgeConnectivity::kInvalid &&
                broken.face_tile[twin / 3] == broken.face_tile[f];
      }
      if (inner) {
        broken.face_tile[f] = (broken.face_tile[f] + broken.sites.size() / 2) % broken.sites.size();
        break;
      }
    }
    CHECK_FALSE(check_eck_conditions(m.mesh, m.adjacency, broken).is_ok());
  }
  SECTION("a missing base triangle") {
    Tiling broken = m.tiling;
    broken.base_triangles.pop_back();
    broken.corner_vertex.pop_back();
    CHECK_FALSE(check_eck_conditions(m.mesh, m.adjacency, broken).is_ok());
  }
  SECTION("a base triangle with the wrong orientation") {
    Tiling broken = m.tiling;
    std::swap(broken.base_triangles[0][1], broken.base_triangles[0][2]);
    CHECK_FALSE(check_eck_conditions(m.mesh, m.adjacency, broken).is_ok());
  }
  SECTION("a site outside its tile") {
    Tiling broken = m.tiling;
    broken.sites[0] = broken.sites[1];
    CHECK_FALSE(check_eck_conditions(m.mesh, m.adjacency, broken).is_ok());
    broken = m.tiling;
    const uint32_t far =
        m.mesh.triangles[std::find(broken.face_tile.begin(), broken.face_tile.end(), 1u) -
                         broken.face_tile.begin()][0];
    if (far != broken.sites[1]) {
      broken.sites[0] = far;
      CHECK_FALSE(check_eck_conditions(m.mesh, m.adjacency, broken).is_ok());
    }
  }
  SECTION("two tiles merged") {
    Tiling broken = m.tiling;
    for (uint32_t& t : broken.face_tile) {
      if (t == 1) t = 0;
    }
    CHECK_FALSE(check_eck_conditions(m.mesh, m.adjacency, broken).is_ok());
  }
}

TEST_CASE("Meshes too small to tile and bad options are refused", "[tiling]") {
  SECTION("a single triangle") {
    TriMesh mesh{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}};
    auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
    Result<Tiling> tiling = build_voronoi_tiling(mesh, adjacency.value(), TilingOptions{});
    REQUIRE_FALSE(tiling.is_ok());
    CHECK(tiling.status().code() == StatusCode::kInvalidMesh);
    CHECK(tiling.status().message().find("component 0 has only 1 faces") != std::string::npos);
  }
  SECTION("a tetrahedron") {
    TriMesh mesh{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                 {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}};
    auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
    REQUIRE(adjacency.is_ok());
    Result<Tiling> tiling = build_voronoi_tiling(mesh, adjacency.value(), TilingOptions{});
    REQUIRE_FALSE(tiling.is_ok());
    CHECK(tiling.status().code() == StatusCode::kInvalidMesh);
  }
  SECTION("an octahedron: too coarse, refused with a clear error rather than a hang") {
    TriMesh mesh{
        {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
        {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}}};
    auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
    REQUIRE(adjacency.is_ok());
    Result<Tiling> tiling = build_voronoi_tiling(mesh, adjacency.value(), TilingOptions{});
    if (tiling.is_ok()) {
      require_valid_tiling(mesh, adjacency.value(), tiling.value());
    } else {
      CHECK(tiling.status().code() == StatusCode::kLimitExceeded);
      CHECK_FALSE(tiling.status().message().empty());
    }
  }
  SECTION("a strip one face wide: no interior vertex") {
    const TriMesh mesh = test::planar_grid(30, 1);
    auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
    Result<Tiling> tiling = build_voronoi_tiling(mesh, adjacency.value(), TilingOptions{});
    CHECK(tiling.status().code() == StatusCode::kInvalidMesh);
    CHECK(tiling.status().message().find("no interior vertex") != std::string::npos);
  }
  SECTION("a hole one edge away from the outer boundary") {
    const TriMesh mesh = grid_with_holes(20, 1, 1);
    auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
    REQUIRE(adjacency.is_ok());
    Result<Tiling> tiling = build_voronoi_tiling(mesh, adjacency.value(), TilingOptions{});
    CHECK(tiling.status().code() == StatusCode::kInvalidMesh);
    CHECK(tiling.status().message().find("joined by the interior edge") != std::string::npos);
    // Splitting the edges between the loops makes it tileable, with the same loops.
    size_t splits = 0;
    Result<TriMesh> separated = separate_boundary_loops(mesh, &splits);
    REQUIRE(separated.is_ok());
    CHECK(splits > 0);
    CHECK(separated.value().positions.size() == mesh.positions.size() + splits);
    CHECK(separated.value().face_count() == mesh.face_count() + 2 * splits);
    auto split_adjacency =
        HalfedgeConnectivity::build(separated.value().vertex_count(), separated.value().triangles);
    REQUIRE(split_adjacency.is_ok());
    CHECK(std::abs(surface_area(separated.value()) - surface_area(mesh)) < 1e-12);
    Result<Tiling> split_tiling =
        build_voronoi_tiling(separated.value(), split_adjacency.value(), TilingOptions{});
    INFO(split_tiling.status().to_string());
    REQUIRE(split_tiling.is_ok());
    require_valid_tiling(separated.value(), split_adjacency.value(), split_tiling.value());
    // A mesh with nothing to split comes back unchanged.
    const TriMesh sphere = test::icosphere(2);
    Result<TriMesh> same = separate_boundary_loops(sphere, &splits);
    REQUIRE(same.is_ok());
    CHECK(splits == 0);
    CHECK(same.value().triangles == sphere.triangles);
  }
  SECTION("an empty mesh") {
    TriMesh mesh;
    auto adjacency = HalfedgeConnectivity::build(0, mesh.triangles);
    CHECK(build_voronoi_tiling(mesh, adjacency.value(), TilingOptions{}).status().code() ==
          StatusCode::kInvalidMesh);
  }
  SECTION("negative options") {
    const TriMesh mesh = test::icosphere(2);
    auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
    TilingOptions options;
    options.target_base_faces = -5;
    CHECK(build_voronoi_tiling(mesh, adjacency.value(), options).status().code() ==
          StatusCode::kInvalidArgument);
    options.target_base_faces = 0;
    options.relaxation_rounds = -1;
    CHECK(build_voronoi_tiling(mesh, adjacency.value(), options).status().code() ==
          StatusCode::kInvalidArgument);
  }
}

TEST_CASE("Vertex tiles and tile colours for debugging output", "[tiling][real]") {
  const test::TiledMesh& m = tiled_real_mesh("knot1.off");
  const std::vector<uint32_t> vt = vertex_tiles(m.mesh, m.adjacency, m.tiling);
  REQUIRE(vt.size() == m.mesh.vertex_count());
  for (uint32_t t = 0; t < m.tiling.sites.size(); ++t) CHECK(vt[m.tiling.sites[t]] == t);
  const auto colors = tile_colors(m.tiling);
  REQUIRE(colors.size() == m.tiling.sites.size());
  // Neighbouring tiles (sharing a base edge) get different colours.
  for (const Triangle& b : m.tiling.base_triangles) {
    for (int k = 0; k < 3; ++k) CHECK(colors[b[k]] != colors[b[(k + 1) % 3]]);
  }
}

}  // namespace
}  // namespace semiwave
