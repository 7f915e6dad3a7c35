#!/usr/bin/env bash
# Assembles the viewer page into SITE_DIR: the page, the decoder's npm package (built by
# tools/build_wasm.sh) and three.js from the pinned npm install (no CDN).
# Usage: tools/viewer/build_site.sh SITE_DIR [WASM_BUILD_DIR]   (default build-wasm)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
site="$(realpath -m "$1")"
wasm_build="$(realpath -m "${2:-$root/build-wasm}")"
package="$wasm_build/npm/semiwave-decoder"
[ -f "$package/semiwave_decoder.wasm" ] || { echo "build_site: run tools/build_wasm.sh first" >&2; exit 1; }

# npm packages exactly as locked; reinstalled only when the lockfile changes.
if ! cmp -s "$here/package-lock.json" "$here/node_modules/.package-lock.json.installed" 2>/dev/null; then
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$here/package-lock.json" "$here/node_modules/.package-lock.json.installed"
fi

mkdir -p "$site/three/build" "$site/three/examples/jsm/controls" "$site/semiwave-decoder"
cp "$here/index.html" "$here/viewer.js" "$here/viewer.css" "$site/"
cp "$package"/* "$site/semiwave-decoder/"
three="$here/node_modules/three"
cp "$three/build/three.module.js" "$three/build/three.core.js" "$site/three/build/"
cp "$three/examples/jsm/controls/OrbitControls.js" "$site/three/examples/jsm/controls/"
echo "build_site: $site"
