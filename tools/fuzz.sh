#!/usr/bin/env bash
# Builds the libFuzzer target over the decoder (clang-14, fuzzer+ASan+UBSan on the decoder
# and its libraries) and runs it for a bounded time, seeded with the golden streams.
# Usage: tools/fuzz.sh [seconds=60]. Exit status non-zero on any crash, leak or timeout.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="${SEMIWAVE_FUZZ_BUILD_DIR:-$root/build-fuzz}"
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSEMIWAVE_BUILD_ENCODER=OFF -DSEMIWAVE_FUZZ=ON \
  -DSEMIWAVE_SANITIZE=fuzzer-no-link,address,undefined >/dev/null
cmake --build "$build" --target fuzz_decoder -j "$(nproc)"
corpus="$build/fuzz-corpus"
mkdir -p "$corpus"
# Seeds: each golden stream behind the mode bytes 0x00 (as is), 0x40 (CRCs rewritten after
# mutation), 0x85 / 0xC0 (fed in 6-byte / 1-byte pieces) and 0x20 / 0x60 (a region client
# fetching indexed chunks, CRCs as is / rewritten).
for g in "$root"/tests/codec/decoder/golden/*.swv; do
  for mode in 00 40 85 c0 20 60; do
    { printf "\\x$mode"; cat "$g"; } > "$corpus/$(basename "$g" .swv)-$mode"
  done
done
cd "$build"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ./tools/fuzz/fuzz_decoder -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=8192 -dict="$root/tools/fuzz/decoder.dict" -print_final_stats=1 "$corpus"
