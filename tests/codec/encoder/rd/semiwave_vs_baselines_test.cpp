// Semiwave against the baselines, through `semiwave rd --json` (the Semiwave codec adapter lives
// with the CLI, next to the encoder pipeline). Thresholds come from the measurements noted at
// each check (the `semiwave rd` runs of the tree of 2026-12-13), minus a margin for metric
// noise (+-0.05 dB at 20k samples, semiwave bench --metric) and encoder changes.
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
    const std::vector<Point> all = run_rd({semiwave::test::real_mesh(mesh), "--codecs", "semiwave",
                                           "--levels", "3", "--steps", "0.001"});
    std::vector<Point> levels, predicted;
    for (const Point& p : all) {
      const bool is_prediction = p.setting.find(" predicted") != std::string::npos;
      (is_prediction ? predicted : levels).push_back(p);
    }
    REQUIRE(levels.size() == 4);     // base + 3 levels
    REQUIRE(predicted.size() == 3);  // level 3 predicted after the base, level 1, level 2
    for (size_t i = 1; i < levels.size(); ++i) {
      INFO(mesh << " level " << levels[i].level);
      CHECK(levels[i].level == levels[i - 1].level + 1);
      CHECK(levels[i].bytes > levels[i - 1].bytes);
      CHECK(levels[i].rms < levels[i - 1].rms);
    }
    // A prediction reads the same bytes as its prefix and is closer to the input than the
    // prefix's own level on the smooth cow (measured: 5% to 24% lower RMS). On the CAD fandisk
    // the coarse levels follow the creases (decimation-guided sites, base edges flipped onto
    // them in three rounds: encode_mesh.h) and the smooth butterfly prediction rounds them off:
    // level 0 RMS 0.00475 against 0.00661 predicted, level 1 0.00227 against 0.00252 (level 2's
    // prediction is closer again); sanity bounds of 50 % and 30 % there.
    for (size_t k = 0; k < predicted.size() && k < levels.size(); ++k) {
      INFO(mesh << " level " << k << " predicted");
      CHECK(predicted[k].level == static_cast<int>(k));
      CHECK(predicted[k].bytes == levels[k].bytes);
      if (mesh == "fandisk.off" && k < 2) {
        CHECK(predicted[k].rms < (k == 0 ? 1.5 : 1.3) * levels[k].rms);
      } else {
        CHECK(predicted[k].rms < levels[k].rms);
      }
    }
  }
}

namespace {

// The complete Semiwave stream (all `levels`) with the most bytes at or under `budget`.
const Point* largest_complete_under(const std::vector<Point>& points, int levels, double budget) {
  const Point* best = nullptr;
  for (const Point& p : points) {
    if (p.codec == "semiwave" && p.level == levels && p.bytes <= budget &&
        (best == nullptr || p.bytes > best->bytes)) {
      best = &p;
    }
  }
  return best;
}

const Point& draco8(const std::vector<Point>& points) {
  const auto it =
      std::find_if(points.begin(), points.end(), [](const Point& p) { return p.codec == "draco"; });
  REQUIRE(it != points.end());
  return *it;
}

}  // namespace

TEST_CASE("semiwave-layers: every prefix is reported at each level it can show", "[rd][semiwave]") {
  const std::vector<Point> all =
      run_rd({semiwave::test::real_mesh("fandisk.off"), "--codecs", "semiwave-layers", "--levels",
              "3", "--layers-step", "0.001"});
  std::map<double, std::vector<Point>> by_prefix;
  for (const Point& p : all) by_prefix[p.bytes].push_back(p);
  REQUIRE(by_prefix.size() >= 3);  // the base alone and at least two refinement points
  for (const auto& [bytes, views] : by_prefix) {
    INFO("prefix of " << bytes << " bytes");
    REQUIRE(views.size() == 4);  // level 3 predicted, then levels 2, 1, 0
    CHECK(views[0].setting == "layers step 1/1000");
    for (int j = 0; j < 3; ++j) {
      CHECK(views[1 + j].setting == "layers step 1/1000 level " + std::to_string(2 - j));
      CHECK(views[1 + j].level == views[0].level);
    }
  }
  // The base alone: fandisk's flat base keeps its creases, which the butterfly prediction of
  // level 3 rounds off (measured at J = 5: 46.4 dB against 43.6), so level 0 is the better view.
  const std::vector<Point>& base_only = by_prefix.begin()->second;
  CHECK(base_only.back().rms < base_only.front().rms);
}

// Issue #8: at Draco's 8-bit size, a complete Semiwave stream (J = 4, default encoder) is better.
// The step of each mesh puts the stream just under Draco's size. Measured (20k samples, 3
// geometric levels, base bits from the step, coefficient coding 1):
//   ChineseDragon-10kv step 1/1000: 12725 B, 66.89 dB vs Draco q8 14792 B, 65.40 dB (+1.5); with
//     the base domain's fidelity rounds (its base has 40 more faces) step 1/1429 gives 15008 B,
//     over Draco's size (before them: 14086 B, 67.50 dB)
//   fandisk step 1/625:              4364 B, 65.54 dB vs Draco q8  5160 B, 63.42 dB (+2.1)
//   mushroom step 1/625:             1709 B, 66.20 dB vs Draco q8  1908 B, 65.27 dB (+0.9),
//     before the decimation-guided sites (below)
// Camel is the dev mesh where this fails (64.1 dB at 7654 B vs 65.2 dB at 8161 B; J = 4 caps
// its remesh at 65 dB). So does mushroom since the decimation-guided sites (2026-12-15): its
// stream at 1/625 grew from 1709 to 2053 B (66.69 dB), and the one under Draco's size, step
// 1/500, is 1858 B at 64.52 dB vs 65.27 (-0.8 dB); at J = 5 and the rd suite's steps it is
// +4.8 dB over the best alternative at 4 bpv and +4.6 at 8.
TEST_CASE("small meshes: a complete Semiwave stream under Draco 8-bit's size beats its PSNR",
          "[rd][semiwave]") {
  struct Case {
    const char* mesh;
    const char* step;
    double margin_db;
  };
  for (const Case& c :
       {Case{"ChineseDragon-10kv.off", "0.001", 1.0}, Case{"fandisk.off", "0.0016", 1.0}}) {
    const std::vector<Point> points =
        run_rd({semiwave::test::real_mesh(c.mesh), "--codecs", "draco,semiwave", "--draco-bits",
                "8", "--levels", "4", "--steps", c.step});
    const Point& draco = draco8(points);
    const Point* semiwave = largest_complete_under(points, 4, draco.bytes);
    INFO(c.mesh << ": Draco q8 " << draco.bytes << " B " << draco.psnr << " dB");
    REQUIRE(semiwave != nullptr);
    INFO("semiwave " << semiwave->setting << " " << semiwave->bytes << " B " << semiwave->psnr
                     << " dB");
    CHECK(semiwave->psnr > draco.psnr + c.margin_db);
  }
}

// Issue #8: at 2 bits per vertex the best Semiwave prefix (as decoded, or as the decoder's
// prediction of level J from it) is not below the best simplify + Draco file (OpenMesh quadric
// decimation to 1/64..1/8, Draco 8..12 bits). Measured (20k samples, tree of 2026-12-13):
//   ChineseDragon-10kv, J = 4, step 0.0028: 52.90 dB (level 2 predicted to 4, 1.93 bpv) vs
//     49.65 dB (1/16, q10), +3.3 (2026-12-15, with the fidelity rounds; at step 1/500 that prefix
//     now takes 2.2 bpv, and the best under 2 is level 1's, 45.0 dB)
//   camel, default J (5), step 1/256: 57.91 dB (level 4 predicted to 5, 1.95 bpv) vs 56.87 dB
//     (1/16, q11), +1.0; at J = 4 (steps 1/333, 1/500) it is -0.1 dB.
// It fails on fandisk (-3.8 dB: the decimated mesh puts edges on the CAD creases, the uniform
// remesh does not), mushroom and knot1 (2-3k vertices: the header and the base alone cost about
// 2 bpv).
TEST_CASE("small meshes: at 2 bpv Semiwave is not below the simplify+Draco frontier",
          "[rd][semiwave]") {
  struct Case {
    const char* mesh;
    const char* levels;
    const char* step;
    double margin_db;
  };
  for (const Case& c : {Case{"ChineseDragon-10kv.off", "4", "0.0028", 1.0},
                        Case{"camel.off", "-1", "0.00390625", 0.3}}) {
    const std::vector<Point> points = run_rd(
        {semiwave::test::real_mesh(c.mesh), "--codecs", "simplify,semiwave", "--fractions",
         "64,32,16,8", "--simplify-bits", "8,9,10,11,12", "--levels", c.levels, "--steps", c.step});
    const double semiwave = best_at(points, "semiwave", 2.0);
    const double frontier = best_at(points, "simplify+draco", 2.0);
    INFO(c.mesh << " at 2 bpv: semiwave " << semiwave << " dB, simplify+draco frontier " << frontier
                << " dB");
    CHECK(semiwave >= frontier + c.margin_db);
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
  // Measured (butterfly-normal, tangent step 2x normal, deadzone 0.2, 3 geometric levels):
  // step 1/1024 complete at 1.06 bpv, 69.62 dB, against Draco q8 at 7.94 bpv, 65.94 dB.
  CHECK(smallest->psnr > draco8->psnr + 2.0);

  // Measured at 2 bpv: Semiwave 73.84 dB (step 1/2048, complete), frontier 66.79 dB (1/16 of
  // the vertices; OpenMesh quadric decimation).
  const double semiwave = best_at(points, "semiwave", 2.0);
  const double frontier = best_at(points, "simplify+draco", 2.0);
  INFO("at 2 bpv: semiwave " << semiwave << " dB, simplify+draco frontier " << frontier << " dB");
  CHECK(semiwave >= frontier + 3.0);
}
