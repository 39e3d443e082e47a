#!/usr/bin/env bash
# The render benchmark on a real GPU through EGL's device platform: frames per second for each method at
# Ren et al. 2010's scale (640x480, 10,000 strands, 40 lights) and at 1920x1080, written to
# scripts/reports/gpu_bench.txt with the card's name. Builds first (scripts/build.sh). Refuses to report a
# software renderer (llvmpipe, softpipe) as a GPU: scripts/render_speed_report.sh is the llvmpipe report.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh" >&2
bench="$root/build/bin/hairshade_render_bench"
out="${1:-$root/scripts/reports/gpu_bench.txt}"
info=$("$bench" --backend egl --frames 1 --width 16 --height 16 --strands 10 --lights 1 2>&1 | head -1)
if [[ "$info" =~ llvmpipe|softpipe|swrast ]] || [[ ! "$info" =~ egl ]]; then
  echo "gpu_bench.sh: no GPU through EGL here ($info); nothing measured" >&2
  exit 2
fi
command -v nvidia-smi >/dev/null && card=$(nvidia-smi --query-gpu=name,driver_version --format=csv,noheader) || card="$info"
fps() { grep -E '^deferred ' | head -1 | awk '{printf "visibility %s ms, shading %s ms, frame %s ms, %s fps", $4, $5, $8, $9}'; }
{
  echo "# hairshade_render_bench on $card, $(date -u +%F); $info"
  for size in "640 480" "1920 1080"; do
    set -- $size
    for method in xu table reference; do
      for shades in 4 1; do
        echo "$1x$2, 4x MSAA, 10,000 strands x 27 segments, 40 lights, $method, max_shades $shades: $(
          "$bench" --backend egl --frames 5 --width "$1" --height "$2" --method "$method" --max-shades "$shades" 2>/dev/null | fps)"
      done
    done
  done
} | tee "$out"
