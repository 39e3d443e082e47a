#!/usr/bin/env bash
# Runs the render benchmarks of scripts/reports/render_speed.md (llvmpipe, 2 cores: about 15 minutes) and
# writes their output to scripts/reports/render_speed_raw.txt. Needs a build (scripts/build.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bench="$root/build/bin/hairshade_render_bench"
out="$root/scripts/reports/render_speed_raw.txt"
{
  echo "# hairshade_render_bench, $(date -u +%F), $(nproc) cores"
  echo "## A: 640x480, 10,000 strands x 27 segments, 40 lights, 4x MSAA; every distinct strand of a pixel shaded; 1x, 2x, 4x the hair layered behind"
  "$bench" --frames 2 --layers 1 2 4
  echo "## B: as A, one shade a pixel (max_shades 1)"
  "$bench" --frames 2 --layers 1 2 4 --max-shades 1
  echo "## C: as B with m = 2 and 3 quadrature intervals"
  "$bench" --frames 2 --m 2 --max-shades 1
  "$bench" --frames 2 --m 3 --max-shades 1
  echo "## D: the forward path against the deferred one: 320x240, 2,000 strands, 2 lights"
  "$bench" --frames 1 --width 320 --height 240 --strands 2000 --lights 2 --layers 1 2 4 --compare-prepass
  echo "## E: one lobe at a time (the others skipped), as A"
  for g in "1 0 0" "0 1 0" "0 0 1"; do echo "gains $g"; "$bench" --frames 1 --gains $g | tail -1; done
  echo "## F: the reference (6,144 directions) against xu (40 lights), as A"
  "$bench" --frames 1 --reference
} 2>&1 | tr '\r' '\n' | grep -v '^reference [0-9]' | tee "$out"
