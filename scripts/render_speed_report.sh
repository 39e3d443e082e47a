#!/usr/bin/env bash
# Runs the render benchmarks behind scripts/reports/render_speed.md (llvmpipe, 2 cores: about 20 minutes)
# and writes their output to scripts/reports/render_speed_raw.txt. Needs a build (scripts/build.sh).
# With section letters as arguments (e.g. `E G`) it runs only those and prints to stdout.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bench="$root/build/bin/hairshade_render_bench"
sections=("$@")
(( ${#sections[@]} )) || sections=(A B C D E F)

section() {
  case "$1" in
  A) echo "## A: 640x480, 10,000 strands x 27 segments, 40 lights, 4x MSAA; every distinct strand of a pixel shaded; 1x, 2x, 4x the hair layered behind"
     "$bench" --frames 2 --layers 1 2 4 ;;
  B) echo "## B: as A, one shade a pixel (max_shades 1)"
     "$bench" --frames 2 --layers 1 2 4 --max-shades 1 ;;
  C) echo "## C: as B with m = 2 and 3 quadrature intervals"
     "$bench" --frames 2 --m 2 --max-shades 1
     "$bench" --frames 2 --m 3 --max-shades 1 ;;
  D) echo "## D: the forward path against the deferred one: 320x240, 2,000 strands, 2 lights"
     "$bench" --frames 1 --width 320 --height 240 --strands 2000 --lights 2 --layers 1 2 4 --compare-prepass ;;
  E) echo "## E: one lobe at a time (the others skipped), as A"
     for g in "1 0 0" "0 1 0" "0 0 1"; do echo "gains $g"; "$bench" --frames 1 --gains $g | tail -2; done ;;
  F) echo "## F: the reference (6,144 directions) against xu (40 lights), as A, and the two images' difference"
     "$bench" --frames 1 --reference --quality --layers 1 ;;
  esac
}

run() {
  echo "# hairshade_render_bench, $(date -u +%F), $(nproc) cores"
  for s in "${sections[@]}"; do section "$s"; done
}

if (( $# )); then
  run 2>&1 | tr '\r' '\n' | grep -v '^reference [0-9]'
else
  run 2>&1 | tr '\r' '\n' | grep -v '^reference [0-9]' | tee "$root/scripts/reports/render_speed_raw.txt"
fi
