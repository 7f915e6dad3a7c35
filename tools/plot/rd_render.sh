#!/usr/bin/env bash
# Re-renders the rate-distortion plots `semiwave rd` wrote (DIR/<mesh>.gp + .dat) as SVG and
# PNG (gnuplot's pngcairo terminal), e.g. after editing a script's style by hand.
#   tools/plot/rd_render.sh DIR
set -euo pipefail
dir="${1:?usage: rd_render.sh DIR}"
cd "$dir"
shopt -s nullglob
for gp in *.gp; do
  case "$gp" in *-png.gp) continue ;; esac
  stem="${gp%.gp}"
  gnuplot "$gp"
  sed -e 's/^set terminal svg .*/set terminal pngcairo size 1100,640/' \
      -e "s/^set output .*/set output \"$stem.png\"/" "$gp" > "$stem-png.gp"
  gnuplot "$stem-png.gp" && rm -f "$stem-png.gp"
  echo "$dir/$stem.svg $dir/$stem.png"
done
