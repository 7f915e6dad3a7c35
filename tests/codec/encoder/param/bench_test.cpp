// The bench-param driver on small discs: every case runs, rows and CSV are complete.
#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "codec/encoder/param/param_benchmark.h"
#include "tests/codec/encoder/param/param_test_support.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

TEST_CASE("the parameterization benchmark runs every case on every disc and writes its CSV") {
  const TriMesh bunny = test::read_off(test::real_mesh("bunny00.off"));
  auto patches = param::geodesic_disc_series(bunny, 1000, {100, 400});
  REQUIRE(patches.is_ok());
  REQUIRE(patches.value().size() == 2);
  const std::vector<param::BenchCase> cases = param::default_bench_cases();
  const auto rows =
      param::run_param_benchmark(patches.value(), cases, 2, param::BoundaryShape::kTriangle);
  REQUIRE(rows.size() == 2 * cases.size());
  for (const param::BenchRow& r : rows) {
    INFO(r.patch << " " << param::bench_case_label(r.bench_case) << ": " << r.error);
    CHECK(r.error.empty());
    CHECK(r.seconds > 0.0);
    CHECK(r.seconds_min <= r.seconds);
    CHECK(r.residual < 1e-9);
    CHECK(r.stretch_l2 >= 1.0);
    if (r.bench_case.weights != param::Weights::kHarmonic) CHECK(r.flipped == 0);
  }
  CHECK(param::bench_case_label(cases[0]) == "shape-preserving/bicgstab-ilut");
  CHECK(param::bench_case_label(cases[1]) == "harmonic/cg-ic");
  const std::string csv = param::bench_rows_csv(rows);
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  CHECK(header.rfind("patch,patch_vertices,method,solver,preconditioner,iterations,seconds,", 0) ==
        0);
  size_t count = 0;
  for (std::string line; std::getline(lines, line);) ++count;
  CHECK(count == rows.size());
}

}  // namespace
}  // namespace semiwave
