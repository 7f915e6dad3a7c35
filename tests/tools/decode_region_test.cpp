// `semiwave decode --region`: the region golden fetched as a range-reading viewer would, the
// same mesh from a copy whose skipped bytes are zero, and a stream without an index refused.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/codec/decoder/golden/golden_hash.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

using test::read_file;
using test::run_cli;
using test::temp_dir;
using test::write_file;

std::string golden(const std::string& name) {
  const char* s = std::getenv("SEMIWAVE_SOURCE_DIR");
  REQUIRE(s != nullptr);
  return test::golden_dir(s) + name + ".swv";
}

nlohmann::json run_json(const std::vector<std::string>& args, int expected_exit = 0) {
  const test::CommandResult r = run_cli(args);
  INFO(r.err);
  REQUIRE(r.exit_code == expected_exit);
  return nlohmann::json::parse(r.out);
}

// The vertex lines of an .off file used by its first `triangles` triangles.
std::vector<std::string> off_region_vertices(const std::string& path, size_t triangles) {
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);  // OFF
  size_t v = 0, f = 0, e = 0;
  in >> v >> f >> e;
  std::getline(in, line);
  std::vector<std::string> vertices(v);
  for (std::string& p : vertices) std::getline(in, p);
  std::vector<std::string> used;
  for (size_t t = 0; t < triangles && t < f; ++t) {
    size_t n = 0, a = 0, b = 0, c = 0;
    in >> n >> a >> b >> c;
    for (size_t i : {a, b, c}) used.push_back(vertices.at(i));
  }
  return used;
}

TEST_CASE("decode --region fetches some regions and reads none of the bytes it skips",
          "[cli][decode][regions]") {
  const std::string stream = golden("ico_regions_j3");
  const nlohmann::json info = run_json({"info", stream, "--json"});
  nlohmann::json groups;
  for (const auto& c : info["chunks"]) {
    if (c.contains("region_index")) groups = c["region_index"]["groups"];
  }
  REQUIRE(groups.size() == 4);
  // A point box at a corner of region 0's box outside the other regions' boxes.
  std::string corners;
  for (int corner = 0; corner < 8 && corners.empty(); ++corner) {
    double p[3];
    bool alone = true;
    for (int k = 0; k < 3; ++k) {
      p[k] = groups[0][(corner >> k) & 1 ? "bbox_max" : "bbox_min"][k];
    }
    for (size_t g = 1; g < groups.size(); ++g) {
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        inside = inside && groups[g]["bbox_min"][k] <= p[k] && p[k] <= groups[g]["bbox_max"][k];
      }
      alone = alone && !inside;
    }
    if (!alone) continue;
    for (int i = 0; i < 6; ++i) {
      corners += (i ? "," : "") + nlohmann::json(p[i % 3]).dump();
    }
  }
  REQUIRE(!corners.empty());
  const std::string dir = temp_dir();
  const nlohmann::json j =
      run_json({"decode", stream, dir + "/region.off", "--region", corners, "--json"});
  const std::string bytes = read_file(stream);
  CHECK(j["regions"] == 4);
  REQUIRE(!j["regions_fetched"].empty());
  CHECK(j["regions_fetched"] == nlohmann::json::array({0}));
  CHECK(j["bytes_fetched"].get<size_t>() < bytes.size());
  CHECK(j["complete"] == true);
  CHECK(j["level"] == 3);

  std::string zeroed(bytes.size(), '\0');
  size_t total = 0;
  for (const auto& range : j["ranges_fetched"]) {
    const size_t b = range[0], e = range[1];
    zeroed.replace(b, e - b, bytes, b, e - b);
    total += e - b;
  }
  CHECK(total == j["bytes_fetched"].get<size_t>());
  write_file(dir + "/zeroed.swv", zeroed);
  const nlohmann::json z =
      run_json({"decode", dir + "/zeroed.swv", dir + "/zeroed.off", "--region", corners, "--json"});
  CHECK(z["ranges_fetched"] == j["ranges_fetched"]);
  CHECK(read_file(dir + "/zeroed.off") == read_file(dir + "/region.off"));
  // The whole zeroed file is not a stream a decoder accepts: the skipped bytes were zero.
  CHECK(run_cli({"decode", dir + "/zeroed.swv", dir + "/whole.off"}).exit_code == 2);
  // --adaptive: region 0's 20 faces at level 3, the other 60 base triangles split where they
  // meet them (swv_decoder_adaptive_mesh; its mesh properties: region_stream_test.cpp).
  const nlohmann::json adaptive = run_json(
      {"decode", stream, dir + "/adaptive.off", "--region", corners, "--adaptive", "--json"});
  CHECK(adaptive["adaptive"] == true);
  CHECK(adaptive["triangles"].get<size_t>() > 20 * 64 + 60);
  CHECK(adaptive["triangles"].get<size_t>() < 2 * 20 * 64);
  // --halo-all-levels: region 0 and the regions sharing a base vertex with it; region 0's
  // faces then have the full stream's vertices exactly (the lines of the .off files, same
  // writer). --halo: the same regions without their finest level, fewer bytes, and region 0's
  // vertices closer to the full stream's than alone (they differ only where a neighbour owns a
  // boundary vertex or its finest details reach across).
  const nlohmann::json exact = run_json(
      {"decode", stream, dir + "/exact.off", "--region", corners, "--halo-all-levels", "--json"});
  CHECK(exact["halo_regions"].get<size_t>() + 1 == exact["regions_fetched"].size());
  CHECK(exact["halo_regions"].get<size_t>() >= 1);
  REQUIRE(run_cli({"decode", stream, dir + "/full.off"}).exit_code == 0);
  const std::vector<std::string> full = off_region_vertices(dir + "/full.off", 20 * 64);
  const std::vector<std::string> alone = off_region_vertices(dir + "/region.off", 20 * 64);
  CHECK(off_region_vertices(dir + "/exact.off", 20 * 64) == full);
  CHECK(alone != full);
  const nlohmann::json halo =
      run_json({"decode", stream, dir + "/halo.off", "--region", corners, "--halo", "--json"});
  CHECK(halo["regions_fetched"] == exact["regions_fetched"]);
  CHECK(halo["bytes_fetched"].get<size_t>() < exact["bytes_fetched"].get<size_t>());
  CHECK(halo["bytes_fetched"].get<size_t>() > j["bytes_fetched"].get<size_t>());
  const std::vector<std::string> coarser = off_region_vertices(dir + "/halo.off", 20 * 64);
  auto differing = [&](const std::vector<std::string>& v) {
    size_t n = 0;
    for (size_t i = 0; i < v.size() && i < full.size(); ++i) n += v[i] != full[i] ? 1 : 0;
    return n;
  };
  CHECK(differing(coarser) < differing(alone));
  // A box meeting no region: header, base and index only, the base's prediction.
  const nlohmann::json far = run_json(
      {"decode", stream, dir + "/far.off", "--region", "100,100,100,101,101,101", "--json"});
  CHECK(far["regions_fetched"].empty());
  CHECK(far["bytes_fetched"].get<size_t>() < j["bytes_fetched"].get<size_t>());
}

TEST_CASE("decode --region refuses a stream without a region index", "[cli][decode][regions]") {
  const test::CommandResult r = run_cli(
      {"decode", golden("ico_layers_j3"), temp_dir() + "/x.off", "--region", "0,0,0,1,1,1"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("no region index") != std::string::npos);
}

}  // namespace
}  // namespace semiwave
