#!/usr/bin/env bash
# The robustness sweep: every mesh file of the CGAL demo corpus (all of data/ in Debian's
# libcgal-demo: .off .obj .ply .stl), encoded with the defaults and decoded, as a new user
# would. Usage: tools/corpus_sweep.sh OUT_DIR [-j JOBS]
#
# Writes OUT_DIR/sweep.tsv, one row per file:
#   file, input vertices and faces (as read), repairs (what repair_mesh changed),
#   base-domain path per component, encode exit code, decode exit code, encode seconds,
#   stream bytes, levels, PSNR of the finest decoded level against the file (dB, `semiwave
#   compare`), and the error message of a refused file;
# OUT_DIR/summary.txt ends with one summary line. The goal: every file with a face encodes and
# decodes (exit 0), files without faces (point sets) exit 2 with a clear message, no exit 3,
# no crash, nothing over 60 s. Exits non-zero when the goal is missed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:?usage: tools/corpus_sweep.sh OUT_DIR [-j JOBS]}"
jobs=2
if [ "${2:-}" = "-j" ]; then jobs="${3:?-j needs a number}"; fi
build="${SEMIWAVE_BUILD_DIR:-$root/build}"
semiwave="$build/tools/semiwave"
corpus="${SEMIWAVE_CORPUS_DIR:-$HOME/.cache/semiwave/corpus}"
limit=60  # seconds: the goal; the hard timeout below is twice that

[ -x "$semiwave" ] || "$root/tools/setup.sh" "$build"
command -v jq >/dev/null || {
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends jq \
    || { $sudo apt-get update -q && $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q jq; }
}

if [ ! -d "$corpus/data" ]; then
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
  (cd "$work" && { apt-get download libcgal-demo >/dev/null 2>&1 ||
    { apt-get update -q >/dev/null 2>&1 || true; apt-get download libcgal-demo; }; })
  dpkg -x "$work"/libcgal-demo_*.deb "$work/extracted"
  mkdir -p "$corpus"
  tar -xzf "$work/extracted/usr/share/doc/libcgal-dev/data.tar.gz" -C "$corpus"
fi

mkdir -p "$out/files"
out="$(cd "$out" && pwd)"
find "$corpus/data" -type f \( -iname '*.off' -o -iname '*.obj' -o -iname '*.ply' -o -iname '*.stl' \) \
  | sed "s|^$corpus/||" | sort > "$out/files.txt"

# One file: encode, decode the finest level, compare; one TSV row on stdout.
sweep_one() {
  local rel="$1" name dir start end rc drc=- seconds psnr=- bytes=- levels=- repairs=- paths=- message=""
  name="$(echo "$rel" | tr '/' '_')"
  dir="$out/files/$name"
  mkdir -p "$dir"
  start=$(date +%s.%N)
  set +e
  timeout $((2 * limit)) "$semiwave" encode "$corpus/$rel" "$dir/stream.swv" --json \
    > "$dir/encode.json" 2> "$dir/encode.err"
  rc=$?
  set -e
  end=$(date +%s.%N)
  seconds=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }')
  local vertices=- faces=-
  if "$semiwave" info "$corpus/$rel" --json > "$dir/info.json" 2> /dev/null; then :; fi
  if [ -s "$dir/info.json" ] && jq -e . "$dir/info.json" > /dev/null 2>&1; then
    vertices=$(jq -r '.read.file_vertices // .vertices // "-"' "$dir/info.json")
    faces=$(jq -r '.read.file_faces // .faces // "-"' "$dir/info.json")
  fi
  if [ "$rc" -eq 0 ]; then
    bytes=$(jq -r '.bytes' "$dir/encode.json")
    levels=$(jq -r '.levels' "$dir/encode.json")
    repairs=$(jq -r '(.repairs // {}) | del(.changed, .input_vertices, .input_faces,
                     .output_vertices, .output_faces) | to_entries | map(select(.value != 0))
                     | map("\(.key)=\(.value)") | join(",") | if . == "" then "none" else . end' \
      "$dir/encode.json")
    paths=$(jq -r '(.base_domain // []) | group_by(.path) | map("\(length) \(.[0].path)")
                   | join(", ")' "$dir/encode.json")
    set +e
    timeout $((2 * limit)) "$semiwave" decode "$dir/stream.swv" "$dir/finest.ply" \
      > /dev/null 2> "$dir/decode.err"
    drc=$?
    set -e
    if [ "$drc" -eq 0 ]; then
      psnr=$("$semiwave" compare "$corpus/$rel" "$dir/finest.ply" --samples 50000 --json 2>/dev/null \
        | jq -r 'if .identical then "inf" else (.psnr * 100 | round / 100) end' || echo "-")
    fi
  else
    message="$(tail -n 1 "$dir/encode.err" | tr '\t' ' ' | cut -c1-160)"
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$rel" "$vertices" "$faces" \
    "$repairs" "$paths" "$rc" "$drc" "$seconds" "$bytes" "$levels" "$psnr" "$message"
}
export -f sweep_one
export out corpus semiwave limit

printf 'file\tvertices\tfaces\trepairs\tbase_domain\tencode_exit\tdecode_exit\tseconds\tbytes\tlevels\tpsnr_db\tmessage\n' \
  > "$out/sweep.tsv"
xargs -a "$out/files.txt" -P "$jobs" -I{} bash -c 'sweep_one "$1"' _ {} | sort >> "$out/sweep.tsv"

# The goal, counted from the table. A file without faces must exit 2 saying so.
awk -F'\t' -v limit="$limit" '
  NR == 1 { next }
  {
    files++
    if ($6 == 0 && $7 == 0) ok++
    else if ($6 == 2 && $12 ~ /no faces/) nofaces++
    else { failed++; failures = failures "\n  " $1 " (encode " $6 ", decode " $7 "): " $12 }
    if ($6 == 3 || $7 == 3) internal++
    if ($6 > 128 || $7 > 128) crashed++
    if ($8 + 0 > limit) { slow++; slow_files = slow_files " " $1 }
    if ($8 + 0 > slowest) { slowest = $8 + 0; slowest_file = $1 }
    if ($4 != "none" && $4 != "-") repaired++
    if ($5 ~ /identity|refined/) fallback++
  }
  END {
    printf "%d files: %d encoded and decoded, %d without faces (exit 2), %d failed; ", files, ok, nofaces, failed
    printf "%d repaired, %d with a fallback base domain; %d internal errors, %d crashes, ", repaired, fallback, internal, crashed
    printf "%d over %d s (slowest %.1f s, %s)\n", slow, limit, slowest, slowest_file
    if (failures != "") printf "failed:%s\n", failures
    if (slow_files != "") printf "over %d s:%s\n", limit, slow_files
    exit (failed + internal + crashed + slow > 0)
  }' "$out/sweep.tsv" | tee "$out/summary.txt"
