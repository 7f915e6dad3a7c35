#!/usr/bin/env bash
# Coefficient coding 0 against 1 (spec/FORMAT.md 9.5), side by side in one run: bytes of all
# LEVL chunks per mesh and step (J = 4, same base mesh and integers, only the coding differs),
# then the whole-stream decode time of the two streams (semiwave bench-decode, thread CPU time,
# best of --repeat, the two streams alternated).
# Usage: tools/coefficient_coding_study.sh [BUILD_DIR] [MESH...]
#   BUILD_DIR: a build with the `semiwave` target (default build); meshes from
#   tools/fetch_test_data.sh (default bunny00 camel fandisk ChineseDragon-10kv).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cli="${1:-$root/build}/tools/semiwave"
shift || true
meshes=("$@")
[[ ${#meshes[@]} -gt 0 ]] || meshes=(bunny00 camel fandisk ChineseDragon-10kv)
data="${SEMIWAVE_DATA_DIR:-$HOME/.cache/semiwave/meshes}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

level_bytes() {  # total LEVL chunk bytes and zero-run parts from `encode --json`
  python3 -c 'import json,sys
j=json.load(open(sys.argv[1])); l=j["level_sizes"][1:]
print(sum(x["chunk_bytes"] for x in l), sum(x["zero_run_parts"] for x in l), len(l))' "$1"
}

printf "%-20s %-8s %10s %10s %8s %s\n" mesh step coding0 coding1 "1/0" "zero-run levels"
total0=0
total1=0
for m in "${meshes[@]}"; do
  for step in 0.004 0.001 0.00025; do
    for c in 0 1; do
      "$cli" encode "$data/$m.off" "$out/$m-$step-$c.swv" --levels 4 --step "$step" \
        --coefficient-coding "$c" --json >"$out/$m-$step-$c.json"
    done
    read -r b0 _ _ < <(level_bytes "$out/$m-$step-0.json")
    read -r b1 z1 n1 < <(level_bytes "$out/$m-$step-1.json")
    total0=$((total0 + b0))
    total1=$((total1 + b1))
    printf "%-20s %-8s %10d %10d %8.3f %d of %d\n" "$m" "$step" "$b0" "$b1" \
      "$(python3 -c "print($b1 / $b0)")" "$z1" "$n1"
  done
done
printf "%-20s %-8s %10d %10d %8.3f\n" total "" "$total0" "$total1" \
  "$(python3 -c "print($total1 / $total0)")"

echo "decode time (whole stream, best of 7, step 0.001):"
for m in "${meshes[@]}"; do
  t=()
  for round in 1 2; do
    for c in 0 1; do
      t+=("$("$cli" bench-decode "$out/$m-0.001-$c.swv" --repeat 7 --json |
        python3 -c 'import json,sys; print(json.load(sys.stdin)["semiwave_decode_seconds"])')")
    done
  done
  python3 -c "import sys
a=[float(x) for x in sys.argv[2:]]; t0=min(a[0],a[2]); t1=min(a[1],a[3])
print(f'{sys.argv[1]:20s} coding0 {1e3*t0:.2f} ms, coding1 {1e3*t1:.2f} ms, ratio {t1/t0:.3f}')" \
    "$m" "${t[@]}"
done
