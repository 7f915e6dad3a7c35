#!/usr/bin/env bash
# The WebAssembly decoder's size and speed, measured side by side in one run (the machine is
# shared: compare the ratios, not the milliseconds). Usage: tools/bench_wasm.sh [RUNS]
#   - module size, raw and gzip -9;
#   - decoding the bunny's default stream (all levels, each copied out as float32): native
#     (native_decode --bench), wasm in Node, wasm in headless Chromium; best of RUNS each;
#   - draco3d (npm, wasm) decoding the input mesh itself (bunny00, draco_encoder defaults) in
#     Node, with positions and indices copied out.
# Needs what tools/viewer_test.sh builds (SEMIWAVE_BUILD_DIR, SEMIWAVE_WASM_BUILD_DIR).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
runs="${1:-15}"
build="$(realpath -m "${SEMIWAVE_BUILD_DIR:-$root/build}")"
wasm_build="$(realpath -m "${SEMIWAVE_WASM_BUILD_DIR:-$root/build-wasm}")"
site="$wasm_build/site"
work="$(mktemp -d)"
trap 'kill ${server:-} 2> /dev/null || true; rm -rf "$work"' EXIT
mesh="${SEMIWAVE_DATA_DIR:-$HOME/.cache/semiwave/meshes}/bunny00.off"
for f in "$build/tools/semiwave" "$build/tools/examples/native_decode" \
         "$wasm_build/npm/semiwave-decoder/semiwave_decoder.wasm" "$site/index.html" "$mesh"; do
  [ -e "$f" ] || { echo "bench_wasm: $f is missing: run tools/viewer_test.sh first" >&2; exit 1; }
done

"$build/tools/semiwave" encode "$mesh" "$site/bench.swv" > /dev/null
# OFF -> OBJ for draco_encoder (Debian's draco 1.5.5, the version of the draco3d package).
awk '/^[[:space:]]*#/ || NF == 0 { next }
     s == 0 { s = (NF > 1) ? 2 : 1; if (NF > 1) { nv = $2; nf = $3 } next }
     s == 1 { nv = $1; nf = $2; s = 2; next }
     s == 2 && nv > 0 { print "v", $1, $2, $3; if (--nv == 0) s = 3; next }
     s == 3 && nf > 0 { printf "f"; for (i = 2; i <= $1 + 1; ++i) printf " %d", $i + 1; print ""; --nf }' \
  "$mesh" > "$work/bunny00.obj"
draco_encoder -i "$work/bunny00.obj" -o "$work/bunny00.drc" > /dev/null

"$build/tools/semiwave" serve "$site" --port 0 > "$work/serve.log" 2>&1 &
server=$!
for _ in $(seq 50); do grep -q "http://" "$work/serve.log" && break; sleep 0.1; done
base="$(grep -o 'http://[^ ]*' "$work/serve.log" | head -1)"

wasm="$wasm_build/npm/semiwave-decoder/semiwave_decoder.wasm"
raw=$(stat -c %s "$wasm")
gz=$(gzip -9 -c "$wasm" | wc -c)
js=$(cat "$wasm_build"/npm/semiwave-decoder/*.js | gzip -9 | wc -c)
{
  "$build/tools/examples/native_decode" --bench "$runs" "$site/bench.swv" | sed 's/^bench/bench native/'
  node "$root/tests/wasm/bench_node.mjs" "$wasm_build/npm/semiwave-decoder" "$site/bench.swv" \
    "$work/bunny00.drc" "$runs"
  node "$root/tests/viewer/bench_browser.mjs" "$base" bench.swv "$runs"
} > "$work/bench.txt"
awk -v raw="$raw" -v gz="$gz" -v js="$js" -v bytes="$(stat -c %s "$site/bench.swv")" '
  { ms[$2] = $3; tri[$2] = $4 }
  END {
    printf "module: semiwave_decoder.wasm %d bytes, %d gzipped (JS wrapper + loader %d gzipped)\n", raw, gz, js
    printf "stream: bunny00 default, %d bytes, %d triangles over all levels\n", bytes, tri["native"]
    printf "%-28s %10s %14s %10s\n", "decoder", "ms (best)", "M triangles/s", "vs native"
    split("native node-wasm chromium", order, " ")
    for (i = 1; i <= 3; ++i) { k = order[i]
      printf "%-28s %10.2f %14.2f %10.2f\n", "semiwave " k, ms[k], tri[k] / ms[k] / 1000, ms[k] / ms["native"] }
    printf "%-28s %10.2f %14.2f %10s\n", "draco3d (input mesh, Node)", ms["draco3d"], tri["draco3d"] / ms["draco3d"] / 1000, "-"
    printf "semiwave node-wasm / draco3d throughput: %.2f\n", (tri["node-wasm"] / ms["node-wasm"]) / (tri["draco3d"] / ms["draco3d"])
  }' "$work/bench.txt"
