#!/usr/bin/env bash
# Installs, builds with warnings as errors, fetches the real meshes and runs every test.
# This is the README's test command; .ci/run calls exactly this.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SEMIWAVE_BUILD_DIR:-$root/build}"
SEMIWAVE_CMAKE_ARGS="-DSEMIWAVE_WERROR=ON ${SEMIWAVE_CMAKE_ARGS:-}" "$root/tools/setup.sh" "$build"
"$root/tools/fetch_test_data.sh"
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" "$@"
