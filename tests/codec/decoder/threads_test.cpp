// swv_decoder_set_threads: the synthesis split over groups of base faces gives the same
// levels, bit for bit, whatever the thread count; bad arguments are refused.
#include <catch2/catch.hpp>

#include "tests/codec/decoder/decoder_test_util.h"

using namespace semiwave;
using namespace semiwave::test;

TEST_CASE("golden streams decode to the pinned levels with any thread count", "[threads]") {
  for (const char* name :
       {"ico_loop_j3", "ico_layouts_j3", "ico_butterfly_normal_crease_j3", "ico_loop_vertex_j3"}) {
    const auto bytes = golden_stream(name);
    const auto pinned = golden_digests(name);
    for (int threads : {1, 2, 3, 7, 64}) {
      INFO(name << ", " << threads << " threads");
      Decoder d;
      REQUIRE(d.set_threads(threads) == SWV_OK);
      // Fed in small pieces: levels are synthesized as they complete, incrementally.
      for (size_t i = 0; i < bytes.size(); i += 97) {
        REQUIRE(d.feed(bytes.data() + i, std::min<size_t>(97, bytes.size() - i)) == SWV_OK);
      }
      REQUIRE(d.finish() == SWV_OK);
      REQUIRE(d.levels_ready() == static_cast<int>(pinned.size()));
      for (int k = 0; k < d.levels_ready(); ++k) CHECK(digest(d, k) == pinned[k]);
    }
  }
}

TEST_CASE("set_threads refuses a null decoder and counts below one", "[threads][api]") {
  CHECK(swv_decoder_set_threads(nullptr, 1) == SWV_ERROR_INVALID_ARGUMENT);
  Decoder d;
  CHECK(d.set_threads(0) == SWV_ERROR_INVALID_ARGUMENT);
  CHECK(d.set_threads(-3) == SWV_ERROR_INVALID_ARGUMENT);
  CHECK(d.set_threads(4) == SWV_OK);
}
