// bench-decode's WebAssembly column: the wasm decoder package and draco3d timed in Node by
// tests/wasm/bench_node.mjs (issue 14's script: every level fed and copied out as float32,
// best of R after a warm-up), on the same stream and Draco file as the native row.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "codec/common/status.h"

namespace semiwave::cli {

// {"semiwave_ms", "semiwave_triangles" (all levels, the script's count),
//  "semiwave_triangles_per_second" (finest level's triangles over semiwave_ms, as the native
//  row counts them), "draco3d_ms", "draco3d_triangles_per_second", "semiwave_over_draco3d"}.
// kIoError when node or the script fails.
Result<nlohmann::json> node_wasm_bench(const std::string& package_dir,
                                       const std::vector<uint8_t>& stream,
                                       const std::vector<uint8_t>& draco, int repeat,
                                       size_t finest_triangles);

}  // namespace semiwave::cli
