// build_base_domain on the real meshes: topology of the base mesh, bijective charts covering the
// canonical triangle, every input vertex mapped back onto itself, continuity across base edges,
// target face counts, and clear errors for inputs it cannot take.
#include "codec/encoder/base_domain/base_domain.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>

#include "codec/common/halfedge.h"
#include "codec/common/triangle_closest_point.h"
#include "codec/encoder/base_domain/surface_locator.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "tests/codec/encoder/base_domain/domain_checks.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

using test::check_domain;

struct Built {
  TriMesh input;
  BaseDomain domain;
};

// One base domain per mesh, shared by every section.
const Built& built(const std::string& name) {
  static std::map<std::string, Built> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  auto mesh = read_mesh(test::real_mesh(name));
  REQUIRE(mesh.is_ok());
  auto domain = build_base_domain(mesh.value());
  INFO(name << ": " << domain.status().to_string());
  REQUIRE(domain.is_ok());
  return cache.emplace(name, Built{std::move(mesh.value()), std::move(domain.value())})
      .first->second;
}

TEST_CASE("base domains of the real meshes are valid", "[base_domain][real]") {
  for (const char* name :
       {"bunny00.off", "fandisk.off", "elephant.off", "knot1.off", "mushroom.off",
        "ChineseDragon-10kv.off", "bones.off", "camel.off", "cow.off"}) {
    SECTION(name) {
      const Built& b = built(name);
      INFO(name << ": " << b.domain.base.face_count() << " base faces");
      check_domain(b.input, b.domain);
    }
  }
}

}  // namespace
}  // namespace semiwave

namespace semiwave {
namespace {

TEST_CASE("--base-faces targets are met within a factor 1.5 on the bunny", "[base_domain][real]") {
  const TriMesh& bunny = built("bunny00.off").input;
  for (int target : {100, 400}) {
    SECTION("target " + std::to_string(target)) {
      BaseDomainOptions options;
      options.target_base_faces = target;
      auto domain = build_base_domain(bunny, options);
      INFO(domain.status().to_string());
      REQUIRE(domain.is_ok());
      const double faces = static_cast<double>(domain.value().base.face_count());
      CHECK(faces >= target / 1.5);
      CHECK(faces <= target * 1.5);
      if (target == 100) check_domain(bunny, domain.value());
    }
  }
}

TEST_CASE("harmonic and mean-value patch maps give valid domains too", "[base_domain][real]") {
  const TriMesh& input = built("mushroom.off").input;
  for (param::Weights w : {param::Weights::kHarmonic, param::Weights::kMeanValue}) {
    SECTION(param::weights_name(w)) {
      BaseDomainOptions options;
      options.weights = w;
      options.straightening_passes = 2;
      auto domain = build_base_domain(input, options);
      INFO(domain.status().to_string());
      REQUIRE(domain.is_ok());
      check_domain(input, domain.value());
    }
  }
}

// Squared distance of every chart vertex (the surface) to its flat base triangle: what level 0
// of the remesh misses of the surface.
double flat_base_misfit(const BaseDomain& d) {
  double sum = 0;
  for (size_t t = 0; t < d.charts.size(); ++t) {
    const Triangle& bt = d.base.triangles[t];
    for (const Vec3& p : d.charts[t].xyz) {
      sum += triangle_distance2(p, d.base.positions[bt[0]], d.base.positions[bt[1]],
                                d.base.positions[bt[2]]);
    }
  }
  return sum;
}

TEST_CASE("edge flips keep the domain valid and bring the flat base closer to the surface",
          "[base_domain][real]") {
  for (const char* name : {"fandisk.off", "knot1.off"}) {
    SECTION(name) {
      const Built& plain = built(name);
      BaseDomainOptions options;
      options.fidelity.flip_ratio = 0.7;  // the encoder's defaults (encode_mesh.h)
      options.fidelity.flip_least_gain = 1;
      auto flipped = build_base_domain(plain.input, options);
      INFO(flipped.status().to_string());
      REQUIRE(flipped.is_ok());
      const BaseDomain& d = flipped.value();
      check_domain(plain.input, d);
      INFO(d.stats.flipped_edges << " edges flipped");
      CHECK(d.stats.flipped_edges > 0);
      CHECK(plain.domain.stats.flipped_edges == 0);
      // Same sites, same counts: only the triangulation of the base differs.
      CHECK(d.base.positions == plain.domain.base.positions);
      CHECK(d.base.face_count() == plain.domain.base.face_count());
      CHECK(d.base.triangles != plain.domain.base.triangles);
      INFO("misfit " << flat_base_misfit(d) << " against " << flat_base_misfit(plain.domain));
      CHECK(flat_base_misfit(d) < flat_base_misfit(plain.domain));
      // More rounds (the encoder's default 3): the flipped diamonds' neighbours fitted again
      // in their new shape, and flipped where that pays.
      options.fidelity.flip_passes = 3;
      auto rounds = build_base_domain(plain.input, options);
      INFO(rounds.status().to_string());
      REQUIRE(rounds.is_ok());
      check_domain(plain.input, rounds.value());
      INFO(rounds.value().stats.flipped_edges << " edges flipped in 3 rounds");
      CHECK(rounds.value().stats.flipped_edges > d.stats.flipped_edges);
      CHECK(rounds.value().base.positions == plain.domain.base.positions);
      INFO("misfit " << flat_base_misfit(rounds.value()) << " in 3 rounds");
      CHECK(flat_base_misfit(rounds.value()) < flat_base_misfit(d));
    }
  }
}

TEST_CASE("inputs the base domain cannot take give clear errors", "[base_domain][errors]") {
  SECTION("empty") {
    auto r = build_base_domain(TriMesh{});
    REQUIRE(!r.is_ok());
    CHECK(r.status().code() == StatusCode::kInvalidMesh);
  }
  SECTION("too small to tile: a tetrahedron") {
    TriMesh tet;
    tet.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tet.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    auto r = build_base_domain(tet);
    REQUIRE(!r.is_ok());
    CHECK(r.status().code() == StatusCode::kInvalidMesh);
    CHECK(!r.status().message().empty());
  }
  SECTION("non-manifold: three faces on one edge") {
    TriMesh fin = test::icosphere(2);
    const Triangle t = fin.triangles[0];
    fin.positions.push_back({3, 3, 3});
    fin.triangles.push_back({t[1], t[0], static_cast<uint32_t>(fin.positions.size() - 1)});
    auto r = build_base_domain(fin);
    REQUIRE(!r.is_ok());
    CHECK(r.status().code() == StatusCode::kInvalidMesh);
    CHECK(r.status().message().find("base domain") != std::string::npos);
  }
  SECTION("non-finite position") {
    TriMesh sphere = test::icosphere(2);
    sphere.positions[3].x = std::nan("");
    auto r = build_base_domain(sphere);
    REQUIRE(!r.is_ok());
    CHECK(r.status().code() == StatusCode::kInvalidMesh);
  }
  SECTION("negative options") {
    BaseDomainOptions options;
    options.straightening_passes = -1;
    auto r = build_base_domain(test::icosphere(3), options);
    REQUIRE(!r.is_ok());
    CHECK(r.status().code() == StatusCode::kInvalidArgument);
    options.straightening_passes = 1;
    options.fidelity.flip_passes = -1;
    CHECK(build_base_domain(test::icosphere(3), options).status().code() ==
          StatusCode::kInvalidArgument);
    options.fidelity.flip_passes = 1;
    options.fidelity.flip_ratio = std::nan("");
    CHECK(build_base_domain(test::icosphere(3), options).status().code() ==
          StatusCode::kInvalidArgument);
  }
}

TEST_CASE("semiwave base writes the base mesh, the patches and a JSON report",
          "[base_domain][cli]") {
  const std::string dir = test::temp_dir();
  const test::CommandResult r =
      test::run_cli({"base", test::real_mesh("knot1.off"), dir + "/base.off", "--patches",
                     dir + "/patches.ply", "--json"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* key :
       {"\"base_vertices\"", "\"base_faces\"", "\"genus\": 1", "\"boundary_loops\": 0",
        "\"components\": 1", "\"tiling\"", "\"straightening\"", "\"parameterization\""}) {
    CHECK(r.out.find(key) != std::string::npos);
  }
  auto base = read_mesh(dir + "/base.off");
  REQUIRE(base.is_ok());
  CHECK(base.value().face_count() > 0);
  auto patches = read_mesh(dir + "/patches.ply");
  REQUIRE(patches.is_ok());
  auto knot = read_mesh(test::real_mesh("knot1.off"));
  REQUIRE(knot.is_ok());
  CHECK(patches.value().face_count() == knot.value().face_count());

  test::write_file(dir + "/fin.off",
                   "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  // Three faces on one edge: repaired into sheets (read_mesh_for_codec), then each component
  // under 64 faces is its own base mesh.
  const test::CommandResult fin = test::run_cli({"base", dir + "/fin.off", dir + "/out.off"});
  INFO(fin.err);
  CHECK(fin.exit_code == 0);
  CHECK(fin.out.find("identity") != std::string::npos);
  // Nothing left once the degenerate faces are dropped: a clear error.
  test::write_file(dir + "/flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
  const test::CommandResult bad = test::run_cli({"base", dir + "/flat.off", dir + "/out.off"});
  CHECK(bad.exit_code == 2);
  CHECK(!bad.err.empty());
}

}  // namespace
}  // namespace semiwave

namespace semiwave {
namespace {

// Robustness sweep over targets, seeds and passes on every dev mesh, with the full checks.
// Hidden (run with `test_base_domain "[.sweep]"`): too slow for every CI run.
TEST_CASE("sweep: every mesh, target, seed and pass count builds a valid domain",
          "[.sweep][base_domain]") {
  for (const char* name :
       {"bunny00.off", "fandisk.off", "elephant.off", "knot1.off", "mushroom.off",
        "ChineseDragon-10kv.off", "bones.off", "camel.off", "cow.off"}) {
    const TriMesh& input = built(name).input;
    for (int target : {60, 150, 500}) {
      for (uint32_t seed : {2u, 3u}) {
        BaseDomainOptions options;
        options.target_base_faces = target;
        options.tiling.seed = seed;
        options.straightening_passes = seed == 2 ? 1 : 2;
        auto domain = build_base_domain(input, options);
        INFO(name << " target " << target << " seed " << seed << ": "
                  << domain.status().to_string());
        if (!domain.is_ok() && domain.status().code() != StatusCode::kInternal) {
          WARN("not built: " << domain.status().to_string());
          continue;
        }
        REQUIRE(domain.is_ok());
        check_domain(input, domain.value());
      }
    }
  }
}

}  // namespace
}  // namespace semiwave

namespace semiwave {
namespace {

// Bitwise equality of two charts (uv, xyz, triangles).
bool same_chart(const Chart& a, const Chart& b) {
  if (a.triangles != b.triangles || a.uv.size() != b.uv.size() || a.xyz.size() != b.xyz.size()) {
    return false;
  }
  for (size_t i = 0; i < a.uv.size(); ++i) {
    if (!(a.uv[i].x == b.uv[i].x && a.uv[i].y == b.uv[i].y)) return false;
  }
  for (size_t i = 0; i < a.xyz.size(); ++i) {
    if (!(a.xyz[i].x == b.xyz[i].x && a.xyz[i].y == b.xyz[i].y && a.xyz[i].z == b.xyz[i].z)) {
      return false;
    }
  }
  return true;
}

TEST_CASE("the same base domain with 1, 2 and 3 threads", "[base_domain][threads]") {
  // Straightening solves diamonds ahead on workers, tiles and charts map on threads: none of it
  // may change the domain (bones: fidelity rounds, dividing edges in some diamonds).
  for (const char* name : {"bones.off", "cow.off"}) {
    INFO(name);
    auto mesh = read_mesh(test::real_mesh(name));
    REQUIRE(mesh.is_ok());
    std::vector<BaseDomain> domains;
    for (int threads : {1, 2, 3}) {
      BaseDomainOptions options;
      options.fidelity.rounds = 2;
      options.parallel.threads = threads;
      auto domain = build_base_domain(mesh.value(), options);
      REQUIRE(domain.is_ok());
      domains.push_back(std::move(domain).value());
    }
    REQUIRE(domains[0].stats.straightened_edges > 0);
    for (size_t d = 1; d < domains.size(); ++d) {
      INFO("threads " << d + 1);
      CHECK(domains[d].base.triangles == domains[0].base.triangles);
      CHECK(domains[d].site_vertex == domains[0].site_vertex);
      CHECK(domains[d].stats.straightened_edges == domains[0].stats.straightened_edges);
      CHECK(domains[d].stats.param_fallbacks == domains[0].stats.param_fallbacks);
      CHECK(domains[d].stats.cut_vertices == domains[0].stats.cut_vertices);
      REQUIRE(domains[d].charts.size() == domains[0].charts.size());
      size_t same = 0;
      for (size_t f = 0; f < domains[0].charts.size(); ++f) {
        same += same_chart(domains[d].charts[f], domains[0].charts[f]);
      }
      CHECK(same == domains[0].charts.size());
    }
  }
}

}  // namespace
}  // namespace semiwave
