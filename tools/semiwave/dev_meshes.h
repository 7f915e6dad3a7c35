// The 9 dev meshes (README, "Test data") as paths, for the benchmarks that default to them:
// $SEMIWAVE_DATA_DIR, else ~/.cache/semiwave/meshes (where tools/fetch_test_data.sh puts them).
#pragma once

#include <cstdlib>
#include <string>
#include <vector>

namespace semiwave::cli {

inline std::vector<std::string> dev_mesh_paths() {
  const char* dir = std::getenv("SEMIWAVE_DATA_DIR");
  const char* home = std::getenv("HOME");
  const std::string base =
      dir && *dir ? std::string(dir) : std::string(home ? home : ".") + "/.cache/semiwave/meshes";
  std::vector<std::string> result;
  for (const char* m : {"bunny00", "fandisk", "camel", "elephant", "ChineseDragon-10kv", "knot1",
                        "mushroom", "bones", "cow"}) {
    result.push_back(base + "/" + m + ".off");
  }
  return result;
}

}  // namespace semiwave::cli
