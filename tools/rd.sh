#!/usr/bin/env bash
# The rate-distortion benchmark (issue #8): Semiwave against Draco alone, simplify + Draco and
# Draco LOD chains on the 9 dev meshes (bunny00, fandisk, camel, elephant, ChineseDragon-10kv,
# knot1, mushroom, bones, cow), one command.
# A benchmark, not a CI test: tens of minutes on one core.
#
#   tools/rd.sh [OUT_DIR] [extra `semiwave rd` options, e.g. --simplifier both]
#
# Writes OUT_DIR/rd.csv, OUT_DIR/<mesh>.svg and .png (tools/plot/rd_render.sh) and
# OUT_DIR/summary.txt (also printed); then OUT_DIR/layers/ (issue #16: one 2.0 stream against
# separate encodes; SEMIWAVE_RD_LAYERS=0 skips it) and OUT_DIR/regions.txt (issue #16 part 2:
# the bytes a viewer fetches for a region of 10 % of the surface against the whole stream,
# semiwave bench-regions; SEMIWAVE_RD_REGIONS=0 skips it). Builds the CLI in $SEMIWAVE_BUILD_DIR (default build/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SEMIWAVE_BUILD_DIR:-$root/build}"
out="${1:-$root/rd-results}"
shift || true
if [[ ! -x "$build/tools/semiwave" ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" --target semiwave -j "$(nproc)"
fi
"$root/tools/fetch_test_data.sh"
data="${SEMIWAVE_DATA_DIR:-$HOME/.cache/semiwave/meshes}"
meshes=()
for m in bunny00 fandisk camel elephant ChineseDragon-10kv knot1 mushroom bones cow; do meshes+=("$data/$m.off"); done
mkdir -p "$out"
# 50k metric samples: PSNR within +-0.03 dB across seeds on bunny00 (semiwave bench --metric).
"$build/tools/semiwave" rd "${meshes[@]}" --out "$out" --samples 50000 "$@" | tee "$out/summary.txt"
"$root/tools/plot/rd_render.sh" "$out" > /dev/null
# Issue #16: one format 2.0 stream at the finest step against separate encodes at each step.
if [[ "${SEMIWAVE_RD_LAYERS:-1}" != 0 ]]; then
  mkdir -p "$out/layers"
  "$build/tools/semiwave" rd "${meshes[@]}" --out "$out/layers" --samples 50000 --no-plot \
    --codecs semiwave,semiwave-layers --layers-step 0.0001220703125 \
    --steps 0.001953125,0.0009765625,0.00048828125,0.000244140625,0.0001220703125 "$@" |
    tee "$out/layers/summary.txt"
fi
# Issue #16 part 2: region streams, a region of 10 % of the surface fetched by byte range.
if [[ "${SEMIWAVE_RD_REGIONS:-1}" != 0 ]]; then
  "$build/tools/semiwave" bench-regions "${meshes[@]}" --regions 4,8,16,32 --area 0.1 |
    tee "$out/regions.txt"
fi
echo "rd.sh: results in $out"
