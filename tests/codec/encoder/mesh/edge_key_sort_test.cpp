#include "codec/encoder/mesh/edge_key_sort.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <vector>

namespace {

struct Record {
  uint64_t key;
  uint32_t order;  // position before sorting: shows whether equal keys kept their order
};

uint64_t key(uint32_t lo, uint32_t hi) { return (static_cast<uint64_t>(lo) << 32) | hi; }

// The sort must give exactly std::stable_sort's order, equal keys included.
void check_like_stable_sort(std::vector<Record> records, size_t vertex_count) {
  for (uint32_t i = 0; i < records.size(); ++i) records[i].order = i;
  std::vector<Record> expected = records;
  std::stable_sort(expected.begin(), expected.end(),
                   [](const Record& a, const Record& b) { return a.key < b.key; });
  semiwave::mesh_internal::stable_sort_by_edge_key(&records, vertex_count);
  REQUIRE(records.size() == expected.size());
  for (size_t i = 0; i < records.size(); ++i) {
    INFO("record " << i);
    CHECK(records[i].key == expected[i].key);
    CHECK(records[i].order == expected[i].order);
  }
}

}  // namespace

TEST_CASE("edge key sort: std::stable_sort's order on random edges", "[mesh][edge_key_sort]") {
  std::mt19937 rng(7);
  const uint32_t vertices = 500;
  std::uniform_int_distribution<uint32_t> vertex(0, vertices - 1);
  std::vector<Record> records;
  for (int i = 0; i < 6000; ++i) {
    uint32_t a = vertex(rng), b = vertex(rng);
    if (a > b) std::swap(a, b);
    records.push_back({key(a, b), 0});
    if (i % 3 == 0) records.push_back({key(a, b), 0});  // an edge met twice, as in a mesh
  }
  check_like_stable_sort(records, vertices);
}

TEST_CASE("edge key sort: a vertex of high valence and empty input", "[mesh][edge_key_sort]") {
  // Vertex 0 starts 200 edges (past the insertion sort's limit), in descending order with
  // repeats; vertex 3 none; vertex 5, the last, one.
  std::vector<Record> records;
  for (uint32_t k = 200; k > 0; --k) records.push_back({key(0, k % 50 + 1), 0});
  records.push_back({key(5, 9), 0});
  records.push_back({key(2, 4), 0});
  check_like_stable_sort(records, 6);
  check_like_stable_sort({}, 0);
  check_like_stable_sort({}, 10);
}
