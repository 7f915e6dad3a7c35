// Semiwave against the baselines, through `semiwave rd --json` (the Semiwave codec adapter lives
// with the CLI, next to the encoder pipeline). Thresholds come from the measurements noted at
// each check (tools/rd.sh, 22:50 UTC tree), minus a margin for metric noise (+-0.05 dB at 20k
// samples, semiwave bench --metric) and encoder changes.
#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/test_data.h"

namespace {

struct Point {
  std::string codec, setting;
  int level = 0;
  double bytes = 0, bpv = 0, rms = 0, psnr = 0;
};

std::vector<Point> run_rd(const std::vector<std::string>& extra) {
  std::vector<std::string> args = {
      "rd", "--json", "--no-plot", "--samples", "20000", "--out", semiwave::test::temp_dir()};
  args.insert(args.end(), extra.begin(), extra.end());
  const semiwave::test::CommandResult r = semiwave::test::run_cli(args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j.size() == 1);
  std::vector<Point> points;
  for (const auto& p : j[0]["points"]) {
    REQUIRE(p["psnr"].is_number());
    points.push_back(
        {p["codec"], p["setting"], p["level"], p["bytes"], p["bpv"], p["rms"], p["psnr"]});
  }
  return points;
}

double best_at(const std::vector<Point>& points, const std::string& family, double bpv) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Point& p : points) {
    const bool in = p.codec == family || p.codec.rfind(family + "[", 0) == 0;
    if (in && p.bpv <= bpv) best = std::max(best, p.psnr);
  }
  return best;
}

}  // namespace

TEST_CASE("every Semiwave layer lowers the error and costs bytes", "[rd][semiwave]") {
  // cow, J = 3: RMS 0.0159, 0.0100, 0.0075, 0.0060 (step 1/1000); fandisk J = 3 likewise.
  for (const std::string mesh : {"cow.off", "fandisk.off"}) {
    const std::vector<Point> points = run_rd({semiwave::test::real_mesh(mesh), "--codecs",
                                              "semiwave", "--levels", "3", "--steps", "0.001"});
    REQUIRE(points.size() == 4);  // base + 3 levels
    for (size_t i = 1; i < points.size(); ++i) {
      INFO(mesh << " level " << points[i].level);
      CHECK(points[i].level == points[i - 1].level + 1);
      CHECK(points[i].bytes > points[i - 1].bytes);
      CHECK(points[i].rms < points[i - 1].rms);
    }
  }
}

TEST_CASE("bunny00: Semiwave beats Draco 8-bit and holds the simplify+Draco frontier at 2 bpv",
          "[rd][semiwave]") {
  const std::vector<Point> points =
      run_rd({semiwave::test::real_mesh("bunny00.off"), "--codecs", "draco,simplify,semiwave",
              "--draco-bits", "8", "--fractions", "64,32,16,8", "--simplify-bits", "8,9,10,11,12",
              "--levels", "4", "--steps", "0.0009765625,0.00048828125"});
  const auto draco8 =
      std::find_if(points.begin(), points.end(), [](const Point& p) { return p.codec == "draco"; });
  REQUIRE(draco8 != points.end());
  // The smallest complete Semiwave stream (level J) under Draco's 8-bit size.
  const Point* smallest = nullptr;
  for (const Point& p : points) {
    if (p.codec == "semiwave" && p.level == 4 && p.bytes < draco8->bytes &&
        (smallest == nullptr || p.bytes < smallest->bytes)) {
      smallest = &p;
    }
  }
  REQUIRE(smallest != nullptr);
  INFO("semiwave " << smallest->setting << " " << smallest->bpv << " bpv " << smallest->psnr
                   << " dB vs Draco q8 " << draco8->bpv << " bpv " << draco8->psnr << " dB");
  // Measured (butterfly-normal, tangent step 2x normal, deadzone 0.2): step 1/1024 complete at
  // 1.11 bpv, 69.48 dB, against Draco q8 at 7.94 bpv, 65.94 dB.
  CHECK(smallest->psnr > draco8->psnr + 2.0);

  // Measured at 2 bpv: Semiwave 73.50 dB (step 1/2048, complete at 1.70 bpv), frontier 66.79 dB
  // (1/16 of the vertices, 13 bits; OpenMesh quadric decimation).
  const double semiwave = best_at(points, "semiwave", 2.0);
  const double frontier = best_at(points, "simplify+draco", 2.0);
  INFO("at 2 bpv: semiwave " << semiwave << " dB, simplify+draco frontier " << frontier << " dB");
  CHECK(semiwave >= frontier + 3.0);
}
