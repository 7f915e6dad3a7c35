// The encoder's threads change nothing in the stream: every stage that runs on several threads
// (tiles, charts, geometric regions, parametric samples) merges its items in item order.
#include <atomic>
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/parallel/parallel_for.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "tests/support/test_data.h"

using namespace semiwave;

TEST_CASE("parallel_for: every item once, the lowest failing item's error", "[stream][threads]") {
  for (int threads : {1, 2, 3, 8}) {
    INFO("threads " << threads);
    std::vector<std::atomic<int>> runs(1000);
    const Status ok = parallel::parallel_for(runs.size(), threads, [&](size_t i) {
      ++runs[i];
      return Status::ok();
    });
    CHECK(ok.is_ok());
    size_t once = 0;
    for (const auto& r : runs) once += r.load() == 1;
    CHECK(once == runs.size());
    const Status failed = parallel::parallel_for(1000, threads, [&](size_t i) {
      if (i % 100 == 37) return Status(StatusCode::kInternal, "item " + std::to_string(i));
      return Status::ok();
    });
    CHECK(failed.message() == "item 37");
  }
}

TEST_CASE("encoder: the same stream with 1, 2 and 3 threads", "[stream][threads]") {
  // cow: fidelity rounds, three geometric levels and a parametric one (J = 4).
  auto mesh = read_mesh(test::real_mesh("cow.off"));
  REQUIRE(mesh.is_ok());
  std::vector<std::vector<uint8_t>> streams;
  for (int threads : {1, 2, 3}) {
    stream::EncodeMeshOptions options;
    options.stream.levels = 4;
    options.threads = threads;
    size_t steps = 0;
    options.step_progress = [&](const std::string&, size_t, size_t) { ++steps; };
    auto encoded = stream::encode_mesh(mesh.value(), options);
    REQUIRE(encoded.is_ok());
    CHECK(encoded.value().fidelity_sites > 0);
    CHECK(steps > 0);  // progress within the stages was reported
    streams.push_back(encoded.value().stream.bytes);
  }
  REQUIRE(streams[0].size() > 1000);
  CHECK(streams[1] == streams[0]);
  CHECK(streams[2] == streams[0]);
}
