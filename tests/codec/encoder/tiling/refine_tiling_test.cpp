// refine_voronoi_tiling: sites added where the caller asks, the old ones kept, Eck's conditions
// and the topology intact.
#include <algorithm>
#include <catch2/catch.hpp>
#include <set>

#include "codec/encoder/tiling/surface_topology.h"
#include "codec/encoder/tiling/voronoi_tiling.h"
#include "tests/codec/encoder/tiling/tiling_fixture.h"

namespace semiwave {
namespace {

// The input vertices of tile t (vertices of its faces).
std::vector<uint32_t> tile_vertices(const test::TiledMesh& m, uint32_t t) {
  std::set<uint32_t> vs;
  for (uint32_t f = 0; f < m.mesh.face_count(); ++f) {
    if (m.tiling.face_tile[f] == t)
      vs.insert(m.mesh.triangles[f].begin(), m.mesh.triangles[f].end());
  }
  return {vs.begin(), vs.end()};
}

TEST_CASE("Refining a tiling adds a site in each region and keeps Eck's conditions",
          "[tiling][real]") {
  for (const char* name : {"cow.off", "camel.off", "mushroom.off"}) {
    SECTION(name) {
      const test::TiledMesh& m = test::tiled_real_mesh(name);
      // The three largest tiles' vertices as regions.
      std::vector<std::pair<size_t, uint32_t>> sizes(m.tiling.sites.size());
      for (uint32_t t = 0; t < sizes.size(); ++t) sizes[t] = {0, t};
      for (uint32_t t : m.tiling.face_tile) ++sizes[t].first;
      std::sort(sizes.rbegin(), sizes.rend());
      std::vector<std::vector<uint32_t>> regions;
      for (int i = 0; i < 3; ++i) regions.push_back(tile_vertices(m, sizes[i].second));

      auto refined = refine_voronoi_tiling(m.mesh, m.adjacency, m.tiling, regions, {});
      INFO(refined.status().to_string());
      REQUIRE(refined.is_ok());
      const Tiling& r = refined.value();
      const Status conditions = check_eck_conditions(m.mesh, m.adjacency, r);
      INFO(conditions.to_string());
      REQUIRE(conditions.is_ok());
      // Pruning may drop slivers among the old sites, never a new one.
      CHECK(r.sites.size() > m.tiling.sites.size());
      // Each region holds a site of the new tiling that was no site before.
      const std::set<uint32_t> old_sites(m.tiling.sites.begin(), m.tiling.sites.end());
      const std::set<uint32_t> new_sites(r.sites.begin(), r.sites.end());
      for (const auto& region : regions) {
        CHECK(std::any_of(region.begin(), region.end(),
                          [&](uint32_t v) { return new_sites.count(v) && !old_sites.count(v); }));
      }
      // Most old sites stay (the repair may move a site onto its tile's interior).
      size_t kept = 0;
      for (uint32_t s : m.tiling.sites) kept += new_sites.count(s);
      CHECK(kept >= m.tiling.sites.size() * 9 / 10);
      CHECK(r.base_triangles.size() > m.tiling.base_triangles.size());
      // The dual keeps the input's topology.
      const SurfaceTopology input = surface_topology(m.adjacency, m.mesh.triangles);
      Result<SurfaceTopology> base = surface_topology(r.sites.size(), r.base_triangles);
      REQUIRE(base.is_ok());
      CHECK(base.value().genus == input.genus);
      CHECK(base.value().components == input.components);
      CHECK(base.value().boundary_loops == input.boundary_loops);
    }
  }
}

TEST_CASE("Refining with no region, or regions without a usable vertex, changes nothing",
          "[tiling][real]") {
  const test::TiledMesh& m = test::tiled_real_mesh("cow.off");
  auto same = refine_voronoi_tiling(m.mesh, m.adjacency, m.tiling, {}, {});
  REQUIRE(same.is_ok());
  CHECK(same.value().sites == m.tiling.sites);
  CHECK(same.value().face_tile == m.tiling.face_tile);
  // A region of existing sites only (no vertex may take a second site), and one out of range.
  auto again = refine_voronoi_tiling(m.mesh, m.adjacency, m.tiling,
                                     {m.tiling.sites, {static_cast<uint32_t>(1u << 30)}}, {});
  REQUIRE(again.is_ok());
  CHECK(again.value().sites.size() == m.tiling.sites.size());
}

TEST_CASE("Refining refuses a tiling of another mesh", "[tiling][real]") {
  const test::TiledMesh& cow = test::tiled_real_mesh("cow.off");
  const test::TiledMesh& camel = test::tiled_real_mesh("camel.off");
  auto wrong = refine_voronoi_tiling(cow.mesh, cow.adjacency, camel.tiling, {}, {});
  REQUIRE_FALSE(wrong.is_ok());
  CHECK(wrong.status().code() == StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace semiwave
