#include "tools/semiwave/node_wasm_bench.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace semiwave::cli {
namespace {

// tests/wasm/bench_node.mjs in the source tree (SEMIWAVE_SOURCE_DIR, else from this file).
std::string script_path() {
  const char* source = std::getenv("SEMIWAVE_SOURCE_DIR");
  if (source && *source) return std::string(source) + "/tests/wasm/bench_node.mjs";
  std::string here = __FILE__;
  const size_t slash = here.find_last_of('/');
  if (slash != std::string::npos) here.resize(slash);
  return here + "/../../tests/wasm/bench_node.mjs";
}

bool write_bytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return bool(out);
}

}  // namespace

Result<nlohmann::json> node_wasm_bench(const std::string& package_dir,
                                       const std::vector<uint8_t>& stream,
                                       const std::vector<uint8_t>& draco, int repeat,
                                       size_t finest_triangles) {
  char dir_template[] = "/tmp/semiwave-bench-XXXXXX";
  const char* dir = mkdtemp(dir_template);
  if (dir == nullptr) return Status(StatusCode::kIoError, "cannot create a temporary directory");
  const std::string swv = std::string(dir) + "/bench.swv", drc = std::string(dir) + "/bench.drc";
  if (!write_bytes(swv, stream) || !write_bytes(drc, draco)) {
    return Status(StatusCode::kIoError, std::string("cannot write into ") + dir);
  }
  const std::string command = "node '" + script_path() + "' '" + package_dir + "' '" + swv + "' '" +
                              drc + "' " + std::to_string(repeat) + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return Status(StatusCode::kIoError, "cannot run node");
  std::string output;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int rc = pclose(pipe);
  std::remove(swv.c_str());
  std::remove(drc.c_str());
  std::remove(dir);
  nlohmann::json j;
  std::istringstream lines(output);
  std::string word, name;
  double ms = 0;
  size_t triangles = 0;
  while (lines >> word) {
    if (word != "bench" || !(lines >> name >> ms >> triangles)) continue;
    if (name == "node-wasm") {
      j["semiwave_ms"] = ms;
      j["semiwave_triangles"] = triangles;
      j["semiwave_triangles_per_second"] = double(finest_triangles) / (ms * 1e-3);
    } else if (name == "draco3d") {
      j["draco3d_ms"] = ms;
      j["draco3d_triangles_per_second"] = double(triangles) / (ms * 1e-3);
    }
  }
  if (rc != 0 || !j.contains("semiwave_ms") || !j.contains("draco3d_ms")) {
    return Status(StatusCode::kIoError, "node bench failed: " + command + "\n" + output);
  }
  j["semiwave_over_draco3d"] = j["semiwave_triangles_per_second"].get<double>() /
                               j["draco3d_triangles_per_second"].get<double>();
  return j;
}

}  // namespace semiwave::cli
