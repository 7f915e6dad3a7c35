// The rate-distortion baselines on small real meshes: properties any sane codec sweep has.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/rd/draco_coder.h"
#include "codec/encoder/rd/rd_codec.h"
#include "codec/encoder/rd/rd_suite.h"
#include "codec/encoder/rd/simplify.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

using namespace semiwave;

namespace {

TriMesh load(const std::string& name) {
  auto m = read_mesh(test::real_mesh(name));
  REQUIRE(m.is_ok());
  return std::move(m).value();
}

DistanceOptions quick_metric() {
  DistanceOptions o;
  o.samples = 20000;  // +-0.05 dB on bunny00 (semiwave bench --metric); plenty for orderings
  return o;
}

std::vector<rd::RdPoint> run(const std::string& name, const TriMesh& mesh,
                             const rd::RdCodec& codec) {
  auto points = rd::run_rd(name, mesh, {&codec}, quick_metric());
  REQUIRE(points.is_ok());
  return std::move(points).value();
}

}  // namespace

TEST_CASE("Draco round trip keeps the mesh within half a quantization cell", "[rd][draco]") {
  const TriMesh sphere = test::icosphere(3);
  rd::DracoSettings settings;
  settings.quantization_bits = 10;
  auto bytes = rd::draco_encode(sphere, settings);
  REQUIRE(bytes.is_ok());
  auto decoded = rd::draco_decode(bytes.value());
  REQUIRE(decoded.is_ok());
  CHECK(decoded.value().positions.size() == sphere.positions.size());
  CHECK(decoded.value().triangles.size() == sphere.triangles.size());
  const SurfaceDistance d = surface_distance(sphere, decoded.value(), quick_metric());
  // Cell = 2 / 2^10 of the box side (2): a vertex moves at most sqrt(3)/2 cells; relative to
  // the diagonal 2 sqrt(3), that is 0.5 / 1024.
  CHECK(d.hausdorff <= 0.5 / 1024 + 1e-9);
  CHECK(d.hausdorff > 0);
}

TEST_CASE("Draco coder errors are named", "[rd][draco]") {
  rd::DracoSettings bad;
  bad.quantization_bits = 0;
  CHECK(rd::draco_encode(test::icosphere(1), bad).status().code() == StatusCode::kInvalidArgument);
  CHECK(rd::draco_encode(TriMesh{}, {}).status().code() == StatusCode::kInvalidMesh);
  CHECK(rd::draco_decode({1, 2, 3, 4, 5}).status().code() == StatusCode::kMalformedInput);
  CHECK(rd::draco_decode({}).status().code() == StatusCode::kMalformedInput);
}

TEST_CASE("Draco alone: bytes rise and error falls with the quantization bits", "[rd][draco]") {
  for (const std::string name : {"cow.off", "fandisk.off"}) {
    const TriMesh mesh = load(name);
    const auto codec = rd::make_draco_codec({6, 8, 10, 12, 14});
    const std::vector<rd::RdPoint> points = run(name, mesh, *codec);
    REQUIRE(points.size() == 5);
    for (size_t i = 1; i < points.size(); ++i) {
      INFO(name << " " << points[i].setting);
      CHECK(points[i].bytes > points[i - 1].bytes);
      CHECK(points[i].rms < points[i - 1].rms);
      CHECK(points[i].hausdorff < points[i - 1].hausdorff);
      // Each extra 2 bits halve the cell twice: ideally +12 dB; measured 9.7 (fandisk 12 -> 14,
      // where the input's own precision starts to show) to 12.2.
      CHECK(points[i].psnr - points[i - 1].psnr > 8.5);
      CHECK(points[i].decoded_vertices == mesh.positions.size());
    }
  }
}

TEST_CASE("simplifiers reach the target and keep input positions", "[rd][simplify]") {
  const TriMesh cow = load("cow.off");
  for (rd::Simplifier s : {rd::Simplifier::kMeshoptimizer, rd::Simplifier::kOpenMeshQuadric}) {
    INFO(rd::simplifier_name(s));
    const size_t target = cow.positions.size() / 8;
    auto simplified = rd::simplify(cow, target, s);
    REQUIRE(simplified.is_ok());
    const TriMesh& m = simplified.value();
    CHECK(m.positions.size() <= target + target / 20);
    CHECK(m.positions.size() >= target - target / 20);
    CHECK(m.triangles.size() >= m.positions.size());  // still a surface, not a soup of slivers
    // Edge collapses onto existing vertices: every kept position is an input position.
    std::vector<Vec3> input = cow.positions;
    auto less = [](const Vec3& a, const Vec3& b) {
      return a.x != b.x ? a.x < b.x : (a.y != b.y ? a.y < b.y : a.z < b.z);
    };
    std::sort(input.begin(), input.end(), less);
    for (const Vec3& p : m.positions) {
      CHECK(std::binary_search(input.begin(), input.end(), p, less));
    }
  }
  CHECK(rd::simplify(cow, 2, rd::Simplifier::kMeshoptimizer).status().code() ==
        StatusCode::kInvalidArgument);
  CHECK(rd::simplify(TriMesh{}, 100, rd::Simplifier::kOpenMeshQuadric).status().code() ==
        StatusCode::kInvalidMesh);
}

TEST_CASE("simplify_keeping keeps exactly the given vertices, as a closed surface",
          "[rd][simplify]") {
  const TriMesh cow = load("cow.off");
  std::vector<uint32_t> keep;
  for (uint32_t v = 0; v < cow.positions.size(); v += 23) keep.push_back(v);
  auto kept = rd::simplify_keeping(cow, keep);
  REQUIRE(kept.is_ok());
  const TriMesh& m = kept.value();
  // The result's positions are the kept vertices' (in OpenMesh's order).
  auto less = [](const Vec3& a, const Vec3& b) {
    return a.x != b.x ? a.x < b.x : (a.y != b.y ? a.y < b.y : a.z < b.z);
  };
  std::vector<Vec3> expected, got = m.positions;
  for (uint32_t v : keep) expected.push_back(cow.positions[v]);
  std::sort(expected.begin(), expected.end(), less);
  std::sort(got.begin(), got.end(), less);
  REQUIRE(got.size() == expected.size());
  size_t different = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    different +=
        got[i].x != expected[i].x || got[i].y != expected[i].y || got[i].z != expected[i].z;
  }
  CHECK(different == 0);
  // The cow is a closed genus-0 surface: Euler V - E + F = 2 with E = 3F/2.
  CHECK(m.triangles.size() == 2 * m.positions.size() - 4);
  // Every 23rd vertex, blind to the shape: the free decimation, which also chooses its
  // vertices, is closer to the cow at the same count.
  auto free = rd::simplify(cow, keep.size(), rd::Simplifier::kOpenMeshQuadric);
  REQUIRE(free.is_ok());
  CHECK(surface_distance(cow, free.value(), quick_metric()).psnr >
        surface_distance(cow, m, quick_metric()).psnr);
  CHECK(rd::simplify_keeping(cow, {0, 1, 2}).status().code() == StatusCode::kInvalidArgument);
  CHECK(rd::simplify_keeping(cow, {0, 1, 2, 1u << 30}).status().code() ==
        StatusCode::kInvalidArgument);
}

TEST_CASE("simplify + Draco: more vertices cost more bytes and lower the error", "[rd][simplify]") {
  for (const std::string name : {"cow.off", "fandisk.off"}) {
    const TriMesh mesh = load(name);
    for (rd::Simplifier s : {rd::Simplifier::kMeshoptimizer, rd::Simplifier::kOpenMeshQuadric}) {
      const auto codec = rd::make_simplify_draco_codec(s, {32, 8, 2, 1}, {12});
      const std::vector<rd::RdPoint> points = run(name, mesh, *codec);
      REQUIRE(points.size() == 4);
      for (size_t i = 1; i < points.size(); ++i) {
        INFO(name << " " << rd::simplifier_name(s) << " " << points[i].setting);
        CHECK(points[i].decoded_vertices > points[i - 1].decoded_vertices);
        CHECK(points[i].bytes > points[i - 1].bytes);
        CHECK(points[i].rms < points[i - 1].rms);
      }
    }
  }
}

TEST_CASE("Draco LOD chain counts cumulative bytes and ends at the full mesh", "[rd][lod]") {
  const TriMesh cow = load("cow.off");
  const auto chain = rd::make_draco_lod_codec(rd::Simplifier::kOpenMeshQuadric, 16, {4}, {11});
  const std::vector<rd::RdPoint> points = run("cow", cow, *chain);
  REQUIRE(points.size() == 3);  // 1/16, 1/4, 1/1
  const auto single = rd::make_draco_codec({11});
  const std::vector<rd::RdPoint> full = run("cow", cow, *single);
  CHECK(points.back().decoded_vertices == cow.positions.size());
  CHECK(points.back().psnr == full.front().psnr);   // the same file decodes the same way
  CHECK(points.back().bytes > full.front().bytes);  // plus every coarser file before it
  for (size_t i = 1; i < points.size(); ++i) {
    CHECK(points[i].level == points[i - 1].level + 1);
    CHECK(points[i].bytes > points[i - 1].bytes);
    CHECK(points[i].psnr > points[i - 1].psnr);
  }
}

TEST_CASE("upper envelope, best rate lookup and family selection", "[rd][suite]") {
  auto point = [](const char* codec, double bpv, double psnr) {
    rd::RdPoint p;
    p.codec = codec;
    p.bpv = bpv;
    p.psnr = psnr;
    return p;
  };
  const std::vector<rd::RdPoint> points = {point("draco", 4, 60),
                                           point("draco", 1, 50),
                                           point("draco", 2, 45),
                                           point("draco", 3, 70),
                                           point("draco-lod[openmesh]", 0.5, 40),
                                           point("simplify+draco[meshopt]", 1, 55),
                                           point("simplify+draco[openmesh]", 1, 56)};
  const auto envelope = rd::upper_envelope(rd::select_codec(points, "draco"));
  REQUIRE(envelope.size() == 2);  // (1, 50), (3, 70); (2, 45) and (4, 60) are beaten
  CHECK(envelope[0].bpv == 1);
  CHECK(envelope[1].psnr == 70);
  CHECK(rd::select_codec(points, "draco").size() == 4);
  CHECK(rd::select_codec(points, "simplify+draco").size() == 2);
  CHECK(rd::best_psnr_at(points, 1.0) == 56);
  CHECK(rd::best_psnr_at(points, 3.5) == 70);
  CHECK(std::isinf(rd::best_psnr_at(points, 0.25)));
  const std::string table =
      rd::summary_table("m", points, {"draco", "simplify+draco", "draco-lod"}, "draco", {1, 3});
  CHECK(table.find("70.00") != std::string::npos);
  // The default rates end at 16 bpv; the last line names the subject's best point.
  CHECK(rd::best_point(points).psnr == 70);
  CHECK(rd::best_point(points).bpv == 3);
  const std::string defaults =
      rd::summary_table("m", points, {"draco", "simplify+draco", "draco-lod"}, "draco");
  CHECK(defaults.find("   16.00") != std::string::npos);
  CHECK(defaults.find("haus%diag") != std::string::npos);
  CHECK(defaults.find("draco best point:  level 0, 3.00 bpv, 70.00 dB") != std::string::npos);
}

TEST_CASE("CSV has the documented header and one row per point", "[rd][suite]") {
  rd::RdPoint p;
  p.mesh = "m";
  p.codec = "draco";
  p.setting = "q8";
  p.bytes = 100;
  p.psnr = std::numeric_limits<double>::infinity();
  const std::string path = test::temp_dir() + "/rd.csv";
  REQUIRE(rd::write_csv(path, {p, p}, false).is_ok());
  REQUIRE(rd::write_csv(path, {p}, true).is_ok());
  const std::string csv = test::read_file(path);
  CHECK(csv.rfind("mesh,codec,setting,level,bytes,bpv,rms,hausdorff,psnr,decode_seconds\n", 0) ==
        0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 4);
  CHECK(csv.find(",inf,") != std::string::npos);
  CHECK(rd::write_csv("/nonexistent/dir/rd.csv", {p}, false).code() == StatusCode::kIoError);
}
