#!/usr/bin/env bash
# ctest wasm_decoder_node: the WebAssembly decoder's Node tests (tests/wasm/decoder_test.mjs)
# against this build's native_decode. Builds the module first, or brings it up to date
# (tools/build_wasm.sh). Skips (exit 77) only when node is not installed.
# Usage: run_node_tests.sh WASM_BUILD_DIR NATIVE_DECODE
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
wasm_build="$1"
if ! command -v node > /dev/null; then
  echo "wasm_decoder_node: skipped, node is not installed (tools/viewer_test.sh installs it)"
  exit 77
fi
mkdir -p "$wasm_build"
"$root/tools/build_wasm.sh" "$wasm_build" > "$wasm_build/node-test-build.log" 2>&1 ||
  { cat "$wasm_build/node-test-build.log"; exit 1; }
SEMIWAVE_WASM_PACKAGE="$wasm_build/npm/semiwave-decoder" SEMIWAVE_NATIVE_DECODE="$2" \
  exec node --test "$root/tests/wasm/"
