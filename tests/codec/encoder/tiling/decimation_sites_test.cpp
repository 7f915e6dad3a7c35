// Decimation-guided sites (TilingOptions::decimation_spacing): the survivors of quadric
// decimation, and a tiling that takes its sites there and still meets Eck's conditions.
#include "codec/encoder/tiling/decimation_sites.h"

// GCC 12's maybe-uninitialized false positive in OpenMesh's property storage (as in
// decimation_sites.cpp).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <algorithm>
#include <catch2/catch.hpp>
#include <set>

#include "codec/encoder/mesh/decimation_mesh.h"
#include "codec/encoder/tiling/surface_topology.h"
#include "codec/encoder/tiling/voronoi_tiling.h"
#include "tests/codec/encoder/tiling/tiling_fixture.h"

namespace semiwave {
namespace {

double share_of_survivors(const test::TiledMesh& m, const std::vector<uint32_t>& sites) {
  const std::vector<uint32_t> kept = decimation_survivors(m.mesh, sites.size());
  const std::set<uint32_t> survivors(kept.begin(), kept.end());
  size_t hits = 0;
  for (uint32_t s : sites) hits += survivors.count(s);
  return static_cast<double>(hits) / static_cast<double>(sites.size());
}

TEST_CASE("Decimation survivors are input vertices, about as many as asked", "[tiling][real]") {
  const test::TiledMesh& m = test::tiled_real_mesh("camel.off");
  const std::vector<uint32_t> kept = decimation_survivors(m.mesh, 200);
  CHECK(std::is_sorted(kept.begin(), kept.end()));
  CHECK(std::adjacent_find(kept.begin(), kept.end()) == kept.end());
  CHECK(kept.back() < m.mesh.vertex_count());
  CHECK(kept.size() >= 150);
  CHECK(kept.size() <= 300);
  // Asking for more than the mesh has keeps every vertex.
  CHECK(decimation_survivors(m.mesh, m.mesh.vertex_count()).size() == m.mesh.vertex_count());
}

TEST_CASE("A tiling with decimation-guided sites meets Eck's conditions and keeps them there",
          "[tiling][real]") {
  for (const char* name : {"cow.off", "camel.off", "mushroom.off", "fandisk.off"}) {
    SECTION(name) {
      const test::TiledMesh& m = test::tiled_real_mesh(name);
      TilingOptions options;
      options.decimation_spacing = 0.5;
      auto tiling = build_voronoi_tiling(m.mesh, m.adjacency, options);
      INFO(tiling.status().to_string());
      REQUIRE(tiling.is_ok());
      const Tiling& t = tiling.value();
      const Status conditions = check_eck_conditions(m.mesh, m.adjacency, t);
      INFO(conditions.to_string());
      REQUIRE(conditions.is_ok());
      const SurfaceTopology input = surface_topology(m.adjacency, m.mesh.triangles);
      Result<SurfaceTopology> base = surface_topology(t.sites.size(), t.base_triangles);
      REQUIRE(base.is_ok());
      CHECK(base.value().genus == input.genus);
      CHECK(base.value().boundary_loops == input.boundary_loops);
      // Most sites are where decimation keeps vertices; farthest-point sampling lands there
      // only by chance.
      const double guided = share_of_survivors(m, t.sites);
      const double sampled = share_of_survivors(m, m.tiling.sites);
      INFO("guided " << guided << ", farthest-point " << sampled);
      CHECK(guided >= 0.2);
      CHECK(guided >= 3 * sampled);
      // The same size class as the default tiling (the budget is shared, not added).
      CHECK(t.base_triangles.size() <= m.tiling.base_triangles.size() * 5 / 4);
    }
  }
}

TEST_CASE("A negative decimation spacing is refused", "[tiling][real]") {
  const test::TiledMesh& m = test::tiled_real_mesh("cow.off");
  TilingOptions options;
  options.decimation_spacing = -1;
  auto tiling = build_voronoi_tiling(m.mesh, m.adjacency, options);
  REQUIRE_FALSE(tiling.is_ok());
  CHECK(tiling.status().code() == StatusCode::kInvalidArgument);
}

// DecimationMesh's collapse test must answer as OpenMesh's own on every halfedge, on meshes with
// and without boundaries, before and during a decimation (deleted elements, boundary fans,
// low valences), so that the decimater collapses the same edges.
TEST_CASE("DecimationMesh's collapse test answers as OpenMesh's on every halfedge",
          "[tiling][real]") {
  for (const char* name : {"mushroom.off", "fandisk.off", "bones.off"}) {
    SECTION(name) {
      const test::TiledMesh& m = test::tiled_real_mesh(name);
      for (size_t target :
           {m.mesh.vertex_count(), m.mesh.vertex_count() / 4, size_t{300}, size_t{40}}) {
        DecimationMesh om;
        to_openmesh(m.mesh, &om);
        decimate_quadric(&om, target);
        size_t checked = 0, legal = 0, differ = 0;
        for (const auto h : om.halfedges()) {
          const bool ours = om.is_collapse_ok(h);
          const bool theirs = om.OMesh::is_collapse_ok(h);
          differ += ours != theirs;
          legal += theirs;
          ++checked;
        }
        INFO(name << " decimated to " << target << ": " << checked << " halfedges, " << legal
                  << " legal");
        CHECK(differ == 0);
        CHECK(legal > 0);
        CHECK(legal < checked);
      }
    }
  }
  // The survivors are those of a decimation with OpenMesh's own test.
  const test::TiledMesh& m = test::tiled_real_mesh("mushroom.off");
  OMesh plain;
  to_openmesh(m.mesh, &plain);
  decimate_quadric(&plain, 120);
  std::vector<uint32_t> kept;
  for (const auto v : plain.vertices()) {
    if (!plain.is_isolated(v)) kept.push_back(static_cast<uint32_t>(v.idx()));
  }
  CHECK(decimation_survivors(m.mesh, 120) == kept);
}

}  // namespace
}  // namespace semiwave
