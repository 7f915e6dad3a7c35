#!/usr/bin/env bash
# Serves the viewer page with the Stanford bunny streaming in, and prints the URL to open.
# Usage: tools/viewer.sh [--port N]   (default 8080; after tools/quickstart.sh or tools/test.sh,
# which build the CLI in build/ and fetch the meshes)
#   Builds the wasm decoder (tools/build_wasm.sh) and the page (tools/viewer/build_site.sh),
#   encodes bunny00 at a fine step (72 KB) and serves it all with `semiwave serve` on 127.0.0.1.
#   The page streams at 64 kbit/s (about 9 s) so the refinement can be watched.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
port=8080
[ "${1:-}" = "--port" ] && port="${2:?--port needs a number}"
build="$(realpath -m "${SEMIWAVE_BUILD_DIR:-$root/build}")"
wasm_build="$(realpath -m "${SEMIWAVE_WASM_BUILD_DIR:-$root/build-wasm}")"
[ -x "$build/tools/semiwave" ] || { echo "viewer: run tools/quickstart.sh first (builds $build)" >&2; exit 1; }
command -v npm > /dev/null || {
  echo "viewer: installing nodejs npm"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends nodejs npm
}
mkdir -p "$wasm_build"
"$root/tools/build_wasm.sh" "$wasm_build" > "$wasm_build/viewer-build.log" 2>&1 ||
  { cat "$wasm_build/viewer-build.log"; exit 1; }
"$root/tools/viewer/build_site.sh" "$wasm_build/site" "$wasm_build" > /dev/null
"$root/tools/fetch_test_data.sh" > /dev/null
"$build/tools/semiwave" encode "${SEMIWAVE_DATA_DIR:-$HOME/.cache/semiwave/meshes}/bunny00.off" \
  "$wasm_build/site/bunny.swv" --step 0.00003 > /dev/null
exec "$build/tools/semiwave" serve "$wasm_build/site" --port "$port" \
  --open "index.html?url=bunny.swv&throttle=64"
