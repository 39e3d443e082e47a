#!/usr/bin/env bash
# Runs the render benchmarks behind scripts/reports/render_speed.md and writes their output to
# scripts/reports/render_speed_raw.txt: today's xu, table and reference against commit edcbc05's xu, built
# beside this tree (build/edcbc05, a git worktree) and timed in the same run, alternated configuration by
# configuration so that a change in the machine's load falls on both. Needs a build (scripts/build.sh).
# With section letters as arguments (e.g. `A T`) it runs only those and prints to stdout.
# On llvmpipe, 2 cores: about 25 minutes with every section (R, the reference, takes about 10 of them).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/bin"
bench="$bin/hairshade_render_bench"
base_commit=edcbc05
base_src="$root/build/$base_commit"
base_bench="$base_src/build/bin/hairshade_render_bench"
base_cli="$base_src/build/bin/hairshade"
images="$root/build/render_speed_images"
sections=("$@")
(( ${#sections[@]} )) || sections=(A B C T V I R E)

# the baseline: commit edcbc05 checked out as a worktree under build/ and built there (once)
build_baseline() {
  if [[ ! -x "$base_bench" || ! -x "$base_cli" ]]; then
    echo "building the baseline $base_commit in $base_src (once; a few minutes)" >&2
    if [[ ! -d "$base_src" ]]; then git -C "$root" worktree add --detach "$base_src" "$base_commit" >&2; fi
    cmake -S "$base_src" -B "$base_src/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
    ninja -C "$base_src/build" hairshade hairshade_render_bench >&2
  fi
}

# the bench's `deferred` row: prepass, shading, other, GPU, wall ms
row() { grep -E '^deferred ' | head -1 | awk '{print $4, $5, $8}'; }

# one configuration: baseline then today's, twice, the faster of each; prints both rows and the ratio
versus() {
  local label="$1"; shift
  local b1 b2 t1 t2
  b1=$("$base_bench" "$@" 2>/dev/null | row); t1=$("$bench" "$@" 2>/dev/null | row)
  b2=$("$base_bench" "$@" 2>/dev/null | row); t2=$("$bench" "$@" 2>/dev/null | row)
  python3 - "$label" "$b1" "$b2" "$t1" "$t2" <<'EOF'
import sys
label = sys.argv[1]
b = min((tuple(map(float, r.split())) for r in sys.argv[2:4]), key=lambda r: r[1])
t = min((tuple(map(float, r.split())) for r in sys.argv[4:6]), key=lambda r: r[1])
print(f"{label}: edcbc05 visibility {b[0]:.1f} ms, shading {b[1]:.1f} ms, frame {b[2]:.1f} ms | "
      f"today visibility {t[0]:.1f} ms, shading {t[1]:.1f} ms, frame {t[2]:.1f} ms | "
      f"shading edcbc05/today {b[1] / t[1]:.2f}x, frame {b[2] / t[2]:.2f}x")
EOF
}

# the default scene at the benchmark's scale, headless, background off, linear EXR
render_image() {
  local cli="$1" out="$2"; shift 2
  "$cli" render --scene "$root/data/scenes/default.json" --set hair.procedural.strands=10000 \
    --set render.width=640 --set render.height=480 --set render.background=false "$@" --out "$out" >/dev/null 2>&1
}

section() {
  case "$1" in
  A) echo "## A: benchmark scene (640x480, 4x MSAA, 10,000 strands x 27 segments, 40 lights, m = 4), every distinct strand of a pixel shaded (max_shades 4): edcbc05's xu against today's"
     versus "xu, max_shades 4, m 4" --frames 2 ;;
  B) echo "## B: as A, one shade a pixel (max_shades 1), and m = 3, 2"
     versus "xu, max_shades 1, m 4" --frames 2 --max-shades 1
     versus "xu, max_shades 1, m 3" --frames 2 --max-shades 1 --m 3
     versus "xu, max_shades 1, m 2" --frames 2 --max-shades 1 --m 2 ;;
  C) echo "## C: as A with m = 3 and 2"
     versus "xu, max_shades 4, m 3" --frames 2 --m 3
     versus "xu, max_shades 4, m 2" --frames 2 --m 2 ;;
  T) echo "## T: method table (today) against edcbc05's xu, as A and B"
     local b t
     b=$("$base_bench" --frames 2 2>/dev/null | row); t=$("$bench" --frames 2 --method table 2>/dev/null | row)
     echo "table, max_shades 4: edcbc05 xu [visibility shading frame] $b | today table $t"
     python3 -c "import sys; b=sys.argv[1].split(); t=sys.argv[2].split(); print(f'shading edcbc05 xu / table: {float(b[1])/float(t[1]):.1f}x')" "$b" "$t"
     b=$("$base_bench" --frames 2 --max-shades 1 2>/dev/null | row); t=$("$bench" --frames 2 --max-shades 1 --method table 2>/dev/null | row)
     echo "table, max_shades 1: edcbc05 xu $b | today table $t"
     python3 -c "import sys; b=sys.argv[1].split(); t=sys.argv[2].split(); print(f'shading edcbc05 xu / table: {float(b[1])/float(t[1]):.1f}x')" "$b" "$t" ;;
  V) echo "## V: the visibility pass: one strip a strand against two triangles a segment (today's binary), 1 light"
     "$bench" --frames 3 --lights 1 --m 2 --max-shades 1 --compare-ribbons 2>/dev/null | tail -1 ;;
  I) echo "## I: images (default scene at 10,000 strands, 640x480, background off): today's xu against edcbc05's, and today's table and xu against the reference"
     mkdir -p "$images"
     render_image "$base_cli" "$images/xu_edcbc05.exr"
     render_image "$bin/hairshade" "$images/xu.exr"
     echo "today xu vs edcbc05 xu: $("$bin/hairshade_image_diff" "$images/xu.exr" "$images/xu_edcbc05.exr")"
     render_image "$base_cli" "$images/xu_ecc_edcbc05.exr" --set eccentricity=0.85
     render_image "$bin/hairshade" "$images/xu_ecc.exr" --set eccentricity=0.85
     echo "eccentricity 0.85, today xu vs edcbc05 xu: $("$bin/hairshade_image_diff" "$images/xu_ecc.exr" "$images/xu_ecc_edcbc05.exr")"
     render_image "$bin/hairshade" "$images/table.exr" --method table
     render_image "$bin/hairshade" "$images/reference.exr" --method reference
     echo "xu vs reference: $("$bin/hairshade_image_diff" "$images/xu.exr" "$images/reference.exr")"
     echo "table vs reference: $("$bin/hairshade_image_diff" "$images/table.exr" "$images/reference.exr")"
     echo "table vs xu: $("$bin/hairshade_image_diff" "$images/table.exr" "$images/xu.exr")" ;;
  R) echo "## R: the reference (6,144 directions) against xu (40 lights), as A, and the two images' difference"
     "$bench" --frames 1 --reference --quality --layers 1 2>/dev/null ;;
  E) echo "## E: the editor's latencies (default scene, 1280x800, viewport scale 1): scripts/editor_latency.sh"
     if [[ -x "$root/scripts/editor_latency.sh" ]]; then "$root/scripts/editor_latency.sh"; else echo "(no scripts/editor_latency.sh)"; fi ;;
  esac
}

run() {
  echo "# render speed, $(date -u +%F), $(nproc) cores, today = $(git -C "$root" rev-parse --short HEAD), baseline = $base_commit"
  "$bench" --frames 1 --width 16 --height 16 --strands 10 --lights 1 2>/dev/null | head -1
  for s in "${sections[@]}"; do section "$s"; done
}

build_baseline
if (( $# )); then
  run 2>&1 | tr '\r' '\n' | grep -v '^reference [0-9]'
else
  run 2>&1 | tr '\r' '\n' | grep -v '^reference [0-9]' | tee "$root/scripts/reports/render_speed_raw.txt"
fi
