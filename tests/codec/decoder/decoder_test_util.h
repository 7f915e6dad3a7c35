// Helpers of the decoder tests: golden streams from disk and decoding in one call.
#pragma once

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "codec/decoder/semiwave_decoder.hpp"
#include "tests/codec/decoder/golden/golden_hash.h"
#include "tests/support/test_data.h"

namespace semiwave::test {

inline std::string golden_path(const std::string& file) {
  const char* s = std::getenv("SEMIWAVE_SOURCE_DIR");
  REQUIRE(s != nullptr);
  return golden_dir(s) + file;
}

inline std::vector<uint8_t> golden_stream(const std::string& name) {
  const std::string s = read_file(golden_path(name + ".swv"));
  REQUIRE(!s.empty());
  return std::vector<uint8_t>(s.begin(), s.end());
}

struct LevelDigest {
  size_t vertices = 0, triangles = 0;
  uint64_t hash = 0;
  bool operator==(const LevelDigest& o) const {
    return vertices == o.vertices && triangles == o.triangles && hash == o.hash;
  }
};

// The manifest's digests of `name`, level by level (`file`: layers_points.txt holds the 2.0
// golden's refinement points, one "<name>@<point>" each).
inline std::vector<LevelDigest> golden_digests(const std::string& name,
                                               const std::string& file = "manifest.txt") {
  std::istringstream in(read_file(golden_path(file)));
  std::vector<LevelDigest> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream l(line);
    std::string n, hex;
    size_t level;
    LevelDigest d;
    l >> n >> level >> d.vertices >> d.triangles >> hex;
    if (n != name) continue;
    REQUIRE(level == out.size());
    d.hash = std::stoull(hex, nullptr, 16);
    out.push_back(d);
  }
  REQUIRE(!out.empty());
  return out;
}

inline LevelDigest digest(const Decoder& d, int level) {
  std::vector<double> xyz;
  std::vector<uint32_t> idx;
  REQUIRE(d.mesh(level, &xyz, &idx) == SWV_OK);
  return {xyz.size() / 3, idx.size() / 3, level_hash(xyz, idx)};
}

}  // namespace semiwave::test
