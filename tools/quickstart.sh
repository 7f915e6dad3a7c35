#!/usr/bin/env bash
# The README's first command: installs, builds, fetches the real meshes and runs the main job
# on the scanned Stanford bunny (bunny00.off, 37,706 vertices). Usage: tools/quickstart.sh [mesh.off]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SEMIWAVE_BUILD_DIR:-$root/build}"
"$root/tools/setup.sh" "$build"
"$root/tools/fetch_test_data.sh"
data="${SEMIWAVE_DATA_DIR:-$HOME/.cache/semiwave/meshes}"
mesh="${1:-$data/bunny00.off}"
out="${SEMIWAVE_OUT_DIR:-$root/build/quickstart}"
mkdir -p "$out"
sw="$build/tools/semiwave"
name="$(basename "${mesh%.*}")"

echo "== 1. input mesh: $mesh"
"$sw" info "$mesh"
echo
echo "== 2. encode: base domain, semi-regular remesh, wavelets, stream"
"$sw" encode "$mesh" "$out/$name.swv"
echo
echo "== 3. the stream, chunk by chunk"
"$sw" info "$out/$name.swv"
echo
echo "== 4. progressive decode: every level, then what a viewer has mid-download"
levels=$("$sw" info "$out/$name.swv" | sed -n 's/.*, levels \([0-9]*\),.*/\1/p' | head -n 1)
for level in $(seq 0 "$levels"); do
  "$sw" decode "$out/$name.swv" "$out/${name}_level$level.ply" --level "$level"
done
size=$(stat -c %s "$out/$name.swv")
for fraction in 40 70; do
  "$sw" decode "$out/$name.swv" "$out/${name}_${fraction}pct.ply" --bytes $((size * fraction / 100))
done
echo
echo "outputs in $out"
