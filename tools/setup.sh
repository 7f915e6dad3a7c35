#!/usr/bin/env bash
# Installs everything Semiwave needs on Debian 12 and builds it in Release.
# Idempotent and non-interactive. Usage: tools/setup.sh [build-dir]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"

packages=(
  build-essential cmake pkg-config
  libdraco-dev draco libeigen3-dev libopenmesh-dev libzstd-dev zstd catch2
  libcgal-dev libgmp-dev libmpfr-dev libcli11-dev nlohmann-json3-dev libmeshoptimizer-dev
  libtinygltf-dev
  gnuplot-nox clang-14 libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release ${SEMIWAVE_CMAKE_ARGS:-}
cmake --build "$build" -j "$(nproc)"
