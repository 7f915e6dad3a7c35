// `semiwave param` end to end on real meshes.
#include <catch2/catch.hpp>
#include <string>

#include "tests/codec/encoder/param/param_test_support.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

TEST_CASE("semiwave param writes mushroom's planar map with the same counts") {
  const std::string input = test::real_mesh("mushroom.off");
  const TriMesh original = test::read_off(input);
  const std::string output = test::temp_dir() + "/mushroom_uv.off";
  const test::CommandResult run = test::run_cli(
      {"param", input, output, "--method", "shape-preserving", "--boundary", "square", "--json"});
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("\"flipped\":0"));
  CHECK_THAT(run.out, Catch::Contains("\"method\":\"shape-preserving\""));
  CHECK_THAT(run.out, Catch::Contains("\"stretch_l2\""));
  const TriMesh planar = test::read_off(output);
  REQUIRE(planar.vertex_count() == original.vertex_count());
  REQUIRE(planar.face_count() == original.face_count());
  CHECK(planar.triangles == original.triangles);
  for (const Vec3& p : planar.positions) {
    CHECK(p.z == 0.0);
    CHECK(p.x >= -1e-12);  // inside the unit square
    CHECK(p.x <= 1.0 + 1e-12);
    CHECK(p.y >= -1e-12);
    CHECK(p.y <= 1.0 + 1e-12);
  }
}

TEST_CASE("semiwave param refuses a closed mesh with exit code 2, naming what it is") {
  const test::CommandResult run =
      test::run_cli({"param", test::real_mesh("knot1.off"), test::temp_dir() + "/knot_uv.off"});
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("closed surface (genus 1)"));
}

}  // namespace
}  // namespace semiwave
