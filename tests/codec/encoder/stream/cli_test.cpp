// `semiwave encode`, `decode`, `info` on streams: exit codes, messages naming the chunk, the
// level a prefix yields, and the mesh written.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "codec/encoder/mesh/mesh_io.h"
#include "tests/codec/decoder/golden/golden_hash.h"
#include "tests/support/test_data.h"

using namespace semiwave;

namespace {

std::string golden(const std::string& name) {
  const char* s = std::getenv("SEMIWAVE_SOURCE_DIR");
  REQUIRE(s != nullptr);
  return test::golden_dir(s) + name + ".swv";
}

}  // namespace

TEST_CASE("semiwave decode: whole stream, prefix, corrupt stream, best effort", "[cli]") {
  const std::string dir = test::temp_dir();
  const std::string out = dir + "/level.off";
  auto r = test::run_cli({"decode", golden("ico_loop_j3"), out});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  auto mesh = read_mesh(out);
  REQUIRE(mesh.is_ok());
  CHECK(mesh.value().triangles.size() == 1280);

  r = test::run_cli({"decode", golden("ico_loop_j3"), out, "--level", "1", "--json"});
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["triangles"] == 80);

  // 700 of the 1.4 KB hold the base and level 1 but not level 3.
  r = test::run_cli({"decode", golden("ico_loop_j3"), out, "--bytes", "700", "--json"});
  REQUIRE(r.exit_code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["level"].get<int>() >= 1);
  CHECK(j["level"].get<int>() < 3);
  CHECK_FALSE(j["complete"].get<bool>());
  r = test::run_cli({"decode", golden("ico_loop_j3"), out, "--bytes", "100"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("no level complete") != std::string::npos);
  r = test::run_cli({"decode", golden("ico_loop_j3"), out, "--bytes", "700", "--level", "3"});
  CHECK(r.exit_code != 0);
  CHECK(r.err.find("not available") != std::string::npos);
  // With --predict the same prefix gives level 3 (predicted from the complete levels).
  r = test::run_cli(
      {"decode", golden("ico_loop_j3"), out, "--bytes", "700", "--predict", "--json"});
  REQUIRE(r.exit_code == 0);
  j = nlohmann::json::parse(r.out);
  CHECK(j["level"] == 3);
  CHECK(j["predicted"] == true);
  CHECK(j["triangles"] == 1280);
  mesh = read_mesh(out);
  REQUIRE(mesh.is_ok());
  CHECK(mesh.value().triangles.size() == 1280);

  std::string bytes = test::read_file(golden("ico_loop_j3"));
  bytes[bytes.size() - 40] ^= 0x01;  // inside level 3's chunk
  const std::string corrupt = dir + "/corrupt.swv";
  test::write_file(corrupt, bytes);
  r = test::run_cli({"decode", corrupt, out});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("chunk #4 'LEVL' (level 3)") != std::string::npos);
  CHECK(r.err.find("checksum") != std::string::npos);
  r = test::run_cli({"decode", corrupt, out, "--best-effort"});
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("wrote level 2") != std::string::npos);
  mesh = read_mesh(out);
  REQUIRE(mesh.is_ok());
  CHECK(mesh.value().triangles.size() == 320);

  const std::string text = dir + "/not.swv";
  test::write_file(text, "hello, not a stream");
  r = test::run_cli({"decode", text, out});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("not a Semiwave stream") != std::string::npos);
  r = test::run_cli({"decode", dir + "/missing.swv", out});
  CHECK(r.exit_code == 1);
}

TEST_CASE("semiwave info on a stream lists the header and every chunk", "[cli]") {
  auto r = test::run_cli({"info", golden("ico_butterfly_update_split_j2"), "--json"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["format_version"] == "1.0");
  CHECK(j["header"]["transform"] == "butterfly");
  CHECK(j["header"]["update"] == "edge-eighth");
  CHECK(j["header"]["levels"] == 2);
  CHECK(j["chunks"].front()["type"] == "HEAD");
  CHECK(j["chunks"].back()["type"] == "DONE");
  size_t total = 8;
  for (const auto& c : j["chunks"]) total += c["chunk_bytes"].get<size_t>();
  CHECK(total == j["bytes"].get<size_t>());
  CHECK(j["levels"].size() == 3);
  CHECK(j["valid"] == true);
  r = test::run_cli({"info", golden("ico_loop_j3")});
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("LEVL") != std::string::npos);
}

TEST_CASE("semiwave encode then decode a real mesh", "[cli][dev]") {
  const std::string dir = test::temp_dir();
  const std::string swv = dir + "/fandisk.swv", out = dir + "/fandisk2.ply";
  auto r =
      test::run_cli({"encode", test::real_mesh("fandisk.off"), swv, "--levels", "2", "--json"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["bytes"].get<size_t>() == test::read_file(swv).size());
  CHECK(j["seconds"].contains("remesh"));
  r = test::run_cli({"decode", swv, out});
  REQUIRE(r.exit_code == 0);
  auto mesh = read_mesh(out);
  REQUIRE(mesh.is_ok());
  CHECK(mesh.value().triangles.size() == j["finest_faces"].get<size_t>());
  r = test::run_cli(
      {"encode", test::real_mesh("fandisk.off"), swv, "--step", "0.001", "--psnr", "60"});
  CHECK(r.exit_code != 0);
}

TEST_CASE("semiwave encode --update loop-vertex: Loop only, info names it, decodes", "[cli][dev]") {
  const std::string dir = test::temp_dir();
  const std::string swv = dir + "/mushroom.swv", out = dir + "/mushroom.off";
  auto r = test::run_cli({"encode", test::real_mesh("mushroom.off"), swv, "--levels", "2",
                          "--transform", "loop", "--update", "loop-vertex"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  r = test::run_cli({"info", swv, "--json"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["header"]["transform"] == "loop");
  CHECK(j["header"]["update"] == "loop-vertex");
  CHECK(j["valid"] == true);
  r = test::run_cli({"decode", swv, out});
  CHECK(r.exit_code == 0);
  r = test::run_cli({"info", golden("ico_loop_vertex_j3")});
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("update loop-vertex") != std::string::npos);
  // The default transform (butterfly-normal) takes no update: refused before any work.
  r = test::run_cli(
      {"encode", test::real_mesh("mushroom.off"), swv, "--update", "loop-vertex", "--levels", "2"});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("loop-vertex needs loop") != std::string::npos);
}
