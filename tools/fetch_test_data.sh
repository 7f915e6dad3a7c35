#!/usr/bin/env bash
# Fetches the real test meshes from Debian's libcgal-demo package into a cache folder
# outside git (default ~/.cache/semiwave/meshes; override with SEMIWAVE_DATA_DIR).
# Idempotent: does nothing when every mesh is already there.
set -euo pipefail
dest="${SEMIWAVE_DATA_DIR:-$HOME/.cache/semiwave/meshes}"
meshes=(bunny00 fandisk elephant knot1 mushroom ChineseDragon-10kv bones camel cow)

have_all=1
for m in "${meshes[@]}"; do [ -s "$dest/$m.off" ] || have_all=0; done
if [ "$have_all" = 1 ]; then
  echo "fetch_test_data: meshes already in $dest"
  exit 0
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
if ! apt-get download libcgal-demo >/dev/null 2>&1; then
  apt-get update -q >/dev/null 2>&1 || true
  apt-get download libcgal-demo
fi
dpkg -x libcgal-demo_*.deb extracted
tar -xzf extracted/usr/share/doc/libcgal-dev/data.tar.gz
mkdir -p "$dest"
for m in "${meshes[@]}"; do
  src="$(find . -path "*/data/meshes/$m.off" | head -n 1)"
  [ -n "$src" ] || { echo "fetch_test_data: $m.off not in libcgal-demo" >&2; exit 1; }
  cp "$src" "$dest/$m.off"
done
echo "fetch_test_data: ${#meshes[@]} meshes in $dest"
