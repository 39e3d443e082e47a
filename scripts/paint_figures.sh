#!/usr/bin/env bash
# The README's paint, gradient and colour figures, each by `hairshade render` on the default scene at 400x300:
# before; after a paint stroke (painted in the editor under Xvfb by a script, saved as a preset whose paint
# file render takes as hair.paint); a root-to-tip gradient; redder melanin with per-strand variation; a dye.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${HAIRSHADE_BIN:-$root/build/bin/hairshade}" # HAIRSHADE_BIN: another build's binary
[[ -x "$bin" ]] || "$root/scripts/build.sh"
command -v xvfb-run >/dev/null || { echo "paint_figures: needs xvfb-run (scripts/install_deps.sh)" >&2; exit 2; }
out="$root/scripts/reports"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
size=(--width 400 --height 300)
# the stroke: down the left side of the hair, lighter and warmer, fading across the brush and along the strands
cat > "$work/stroke.json" <<'JSON'
[
  {"panel": false},
  {"paint": [[150, 120], [165, 170], [180, 220]], "radius": 22, "sigma_a_scale": [0.25, 0.3, 0.4], "falloff": 0.6},
  {"paint": [[235, 175], [250, 245]], "radius": 18, "sigma_a_scale": [4, 4, 4], "mask": [0.5, 1], "falloff": 0.5},
  {"report": "paint figures"},
  {"save_preset": "stroke.json.preset.json"}
]
JSON
xvfb-run -a -s "-screen 0 1024x768x24" "$bin" edit --scene "$root/data/scenes/default.json" \
    --script "$work/stroke.json" --size 400x300 --viewport-scale 1
"$bin" render "${size[@]}" --quiet --out "$out/paint_before.png"
"$bin" render "${size[@]}" --quiet --set hair.paint="$work/stroke.json.preset.paint" --out "$out/paint_after.png"
"$bin" render "${size[@]}" --quiet --set hair.gradient.melanin=0.12 --set hair.gradient.start=0.3 \
    --out "$out/gradient.png"
"$bin" render "${size[@]}" --quiet --set hair.melanin.eumelanin=0.3 --set hair.melanin.pheomelanin=1.2 \
    --set hair.variation.melanin=0.5 --set hair.variation.beta_R=0.3 --out "$out/red_variation.png"
"$bin" render "${size[@]}" --quiet --set hair.melanin.eumelanin=0.4 --set hair.dye=0,0.6,1.2 --out "$out/dye.png"
echo "wrote $out/paint_before.png paint_after.png gradient.png red_variation.png dye.png"
