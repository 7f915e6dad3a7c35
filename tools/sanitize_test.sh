#!/usr/bin/env bash
# Builds the format, decoder and mesh input tests with AddressSanitizer + UBSan and runs them:
# every golden prefix, every single-byte change, malformed/forged chunks, limits, the C API; the
# mesh readers, structure scans and repair on bad and real files (the encoder's untrusted input).
# Usage: tools/sanitize_test.sh [--all]   (--all also runs test_stream: encoder round trips,
# golden re-encoding, CLI; it builds the whole encoder). Build dir: $SEMIWAVE_SANITIZE_BUILD_DIR
# (default build-sanitize). Exit status non-zero on any sanitizer report or test failure.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SEMIWAVE_SANITIZE_BUILD_DIR:-$root/build-sanitize}"
tests=(test_format test_decoder test_mesh)
targets=(test_format test_decoder test_mesh)
if [[ "${1:-}" == "--all" ]]; then
  tests+=(test_stream)
  targets+=(test_stream semiwave)
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSEMIWAVE_SANITIZE=address,undefined >/dev/null
cmake --build "$build" --target "${targets[@]}" -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
regex="^($(IFS='|'; echo "${tests[*]}"))\$"
ctest --test-dir "$build" --output-on-failure -R "$regex"
