#!/usr/bin/env bash
# Builds the decoder as WebAssembly and assembles its npm package.
# Usage: tools/build_wasm.sh [BUILD_DIR]   (default build-wasm)
#   - installs Debian's clang 14 wasm32-wasi toolchain and binaryen (wasm-opt);
#   - fetches Debian's zstd 1.5.4 and Draco 1.5.5 source packages (the native build's
#     versions) through a private deb-src list into ~/.cache/semiwave/src (never committed);
#   - builds codec/decoder/wasm (the decoder's own CMake sources, encoder off), with
#     WebAssembly SIMD when SEMIWAVE_WASM_SIMD=ON (default OFF);
#   - writes BUILD_DIR/npm/semiwave-decoder/: the JS module, its types and the .wasm.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(realpath -m "${1:-$root/build-wasm}")"
cache="${XDG_CACHE_HOME:-$HOME/.cache}/semiwave"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"

packages=(clang-14 lld-14 cmake make wasi-libc libc++-14-dev-wasm32 libc++abi-14-dev-wasm32
          libclang-rt-14-dev-wasm32 binaryen dpkg-dev xz-utils)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "build_wasm: installing ${missing[*]}"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# Third-party sources: Debian's own source packages, same versions as libzstd-dev/libdraco-dev.
fetch_source() {  # package version dir
  local package="$1" version="$2" dir="$cache/src/$3"
  [ -f "$dir/.complete" ] && return
  local apt_dir="$cache/apt"
  mkdir -p "$apt_dir/lists/partial" "$cache/src"
  echo "deb-src http://deb.debian.org/debian bookworm main" > "$apt_dir/sources.list"
  local opts=(-o "Dir::Etc::SourceList=$apt_dir/sources.list" -o Dir::Etc::SourceParts=/dev/null
              -o "Dir::State::Lists=$apt_dir/lists" -o APT::Sandbox::User=root)
  [ -n "$(ls "$apt_dir/lists" 2>/dev/null | grep -v partial)" ] || apt-get "${opts[@]}" update -q
  (cd "$cache/src" && apt-get "${opts[@]}" source --download-only "$package=$version" -q)
  rm -rf "$dir"
  (cd "$cache/src" && dpkg-source --no-check -x "${package}_${version}.dsc" "$dir" > /dev/null)
  touch "$dir/.complete"
}
fetch_source libzstd 1.5.4+dfsg2-5 zstd-1.5.4
fetch_source draco 1.5.5+dfsg-2 draco-1.5.5

mkdir -p "$build"
cmake -S "$root/codec/decoder/wasm" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_TOOLCHAIN_FILE="$root/codec/decoder/wasm/wasi_toolchain.cmake" \
  -DSEMIWAVE_ZSTD_SOURCE="$cache/src/zstd-1.5.4" -DSEMIWAVE_DRACO_SOURCE="$cache/src/draco-1.5.5" \
  -DSEMIWAVE_WERROR=ON -DSEMIWAVE_WASM_SIMD="${SEMIWAVE_WASM_SIMD:-OFF}" \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
nice cmake --build "$build" -j "${SEMIWAVE_JOBS:-2}"

package="$build/npm/semiwave-decoder"
mkdir -p "$package"
# wasm-opt -Oz saves only 0.1 % gzipped over -O3 here (136.6 vs 136.8 KB): -O3 it is.
wasm-opt -O3 --strip-debug --strip-producers "$build/semiwave_decoder.wasm" \
  -o "$package/semiwave_decoder.wasm"
for f in package.json semiwave_decoder.js semiwave_decoder.d.ts semiwave_loader.js \
         semiwave_loader.d.ts wasi_shim.js README.md; do
  cp "$root/codec/decoder/wasm/$f" "$package/"
done
raw=$(stat -c %s "$package/semiwave_decoder.wasm")
gz=$(gzip -9 -c "$package/semiwave_decoder.wasm" | wc -c)
echo "build_wasm: $package/semiwave_decoder.wasm: $raw bytes, $gz gzipped"
