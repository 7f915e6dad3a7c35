#!/usr/bin/env bash
# The decoder in the browser, tested end to end. Usage: tools/viewer_test.sh OUT_DIR
#   1. installs Debian's chromium (and node/npm if absent); npm packages from the lockfile;
#   2. builds the wasm decoder (tools/build_wasm.sh), the native CLI and native_decode;
#   3. encodes the bunny, runs the Node tests (tests/wasm: bit-identical to native on every
#      golden stream and on the bunny, prefixes, errors) and type-checks the declarations;
#   4. assembles the viewer page, serves it with `semiwave serve` on 127.0.0.1 and drives
#      headless Chromium through it (tests/viewer/browser_test.mjs): screenshots in OUT_DIR.
# Ends with "N passed, M failed". Env: SEMIWAVE_BUILD_DIR (native, default build),
# SEMIWAVE_WASM_BUILD_DIR (default build-wasm).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:?usage: tools/viewer_test.sh OUT_DIR}")"
build="$(realpath -m "${SEMIWAVE_BUILD_DIR:-$root/build}")"
wasm_build="$(realpath -m "${SEMIWAVE_WASM_BUILD_DIR:-$root/build-wasm}")"
mkdir -p "$out"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"

missing=()
dpkg-query -W -f='${Status}' chromium 2>/dev/null | grep -q "install ok installed" || missing+=(chromium)
command -v node > /dev/null || missing+=(nodejs)
command -v npm > /dev/null || missing+=(npm)
if ((${#missing[@]})); then
  echo "viewer_test: installing ${missing[*]}"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

"$root/tools/build_wasm.sh" "$wasm_build"

# The native side: the CLI (encode, serve) and native_decode. Already built by tools/test.sh
# in CI; configured here with the same options when run alone.
if [ ! -f "$build/CMakeCache.txt" ]; then
  SEMIWAVE_CMAKE_ARGS="-DSEMIWAVE_WERROR=ON ${SEMIWAVE_CMAKE_ARGS:-}" "$root/tools/setup.sh" "$build"
else
  nice cmake --build "$build" -j 2 --target semiwave native_decode
fi
semiwave="$build/tools/semiwave"
native_decode="$build/tools/examples/native_decode"
"$root/tools/fetch_test_data.sh" > /dev/null

# The bunny at a fine step (168 KB, 36 bits per input vertex, J = 6): its header and base mesh are
# 0.65 % of the stream. At the default step (10.7 KB) the header and base mesh alone are 7.4 %.
site="$wasm_build/site"
"$root/tools/viewer/build_site.sh" "$site" "$wasm_build"
"$semiwave" encode "${SEMIWAVE_DATA_DIR:-$HOME/.cache/semiwave/meshes}/bunny00.off" "$site/bunny.swv" \
  --step 0.00003 > "$out/encode.log"
"$semiwave" encode "${SEMIWAVE_DATA_DIR:-$HOME/.cache/semiwave/meshes}/bunny00.off" \
  "$site/bunny_default.swv" >> "$out/encode.log"
# Damaged copies: one byte flipped in the level-3 layer; the first 60 % of the stream.
python3 - "$site/bunny.swv" "$site/bunny_corrupt.swv" "$site/bunny_cut.swv" <<'EOF'
import sys
data = bytearray(open(sys.argv[1], 'rb').read())
open(sys.argv[3], 'wb').write(data[:len(data) * 3 // 5])
data[len(data) // 5] ^= 0x5A
open(sys.argv[2], 'wb').write(data)
EOF
# A region stream (16 regions, the same fine step) for the viewer's range-fetching mode.
"$semiwave" encode "${SEMIWAVE_DATA_DIR:-$HOME/.cache/semiwave/meshes}/bunny00.off" \
  "$site/bunny_regions.swv" --step 0.00003 --format 2 --regions 16 >> "$out/encode.log"
for s in bunny bunny_corrupt bunny_cut bunny_regions; do
  "$native_decode" "$site/$s.swv" > "$out/native_$s.txt"
done

echo "viewer_test: Node tests (tests/wasm)"
node_log="$out/node_test.log"
set +e
SEMIWAVE_WASM_PACKAGE="$wasm_build/npm/semiwave-decoder" SEMIWAVE_NATIVE_DECODE="$native_decode" \
  SEMIWAVE_EXTRA_STREAMS="$site/bunny.swv:$site/bunny_default.swv:$site/bunny_corrupt.swv:$site/bunny_cut.swv" \
  node --test --test-reporter=spec "$root/tests/wasm/" > "$node_log" 2>&1
node_rc=$?
set -e
grep -E "^[[:space:]]*(✔|✖)" "$node_log" | sed 's/^/  /'
node_pass=$(sed -n 's/^ℹ pass \([0-9]*\)$/\1/p' "$node_log")
node_fail=$(sed -n 's/^ℹ fail \([0-9]*\)$/\1/p' "$node_log")
[ "$node_rc" -eq 0 ] || { cat "$node_log"; node_fail=$((${node_fail:-0} > 0 ? node_fail : 1)); }

echo "viewer_test: TypeScript declarations (tests/viewer/types_check.ts, tsc --strict)"
modules="$root/tools/viewer/node_modules"
package="$wasm_build/npm/semiwave-decoder"
cat > "$out/tsconfig.json" <<EOF
{ "compilerOptions": { "noEmit": true, "strict": true, "target": "es2020", "lib": ["es2020", "dom"],
    "module": "nodenext", "moduleResolution": "nodenext", "types": [],
    "paths": { "semiwave-decoder": ["$package/semiwave_decoder.d.ts"],
               "semiwave-decoder/three": ["$package/semiwave_loader.d.ts"],
               "three": ["$modules/@types/three/index.d.ts"] } },
  "files": ["$root/tests/viewer/types_check.ts"] }
EOF
if "$modules/.bin/tsc" -p "$out/tsconfig.json"; then
  echo "  ✔ the declarations type-check a viewer's calls"
  types_pass=1 types_fail=0
else
  types_pass=0 types_fail=1
fi

echo "viewer_test: the viewer page in Chromium"
"$semiwave" serve "$site" --port 0 > "$out/serve.log" 2>&1 &
server=$!
trap 'kill $server 2> /dev/null || true' EXIT
for _ in $(seq 50); do grep -q "http://" "$out/serve.log" && break; sleep 0.1; done
base="$(grep -o 'http://[^ ]*' "$out/serve.log" | head -1)"
set +e
node "$root/tests/viewer/browser_test.mjs" --base "$base" --stream bunny.swv \
  --native "$out/native_bunny.txt" --out "$out" \
  --bad "bunny_corrupt.swv=$out/native_bunny_corrupt.txt,bunny_cut.swv=$out/native_bunny_cut.txt" \
  --regions "bunny_regions.swv=$out/native_bunny_regions.txt" |
  tee "$out/browser_test.log"
set -e
browser_pass=$(sed -n 's/^browser: \([0-9]*\) passed, \([0-9]*\) failed$/\1/p' "$out/browser_test.log")
browser_fail=$(sed -n 's/^browser: \([0-9]*\) passed, \([0-9]*\) failed$/\2/p' "$out/browser_test.log")
[ -n "$browser_pass" ] || browser_fail=1

passed=$((${node_pass:-0} + types_pass + ${browser_pass:-0}))
failed=$((${node_fail:-0} + types_fail + ${browser_fail:-0}))
echo "screenshots: $(cd "$out" && ls viewer_*.png 2> /dev/null | tr '\n' ' ')"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
