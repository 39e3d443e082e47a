#!/usr/bin/env bash
# The editor's latencies on the bundled default scene in a 1280x800 window under Xvfb: for each method
# (xu, table) and viewport scale (1, 0.5), two parameter edits, a camera orbit of 10 degrees, an exposure
# edit and a paint stroke of six points across the hair (one script action: its 40-odd dabs at once): each
# one's first frame, refined frame and longest UI frame while refining, as the script action `report` prints
# them (first_frame_ms, refined_ms, ui_frame_max_ms, ui_frame_after_first_max_ms). Needs a build
# (scripts/build.sh) and xvfb-run. Part of scripts/render_speed_report.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for method in xu table; do
  for scale in 1 0.5; do
    cat > "$work/script.json" <<JSON
[{"panel": true}, {"method": "$method"}, {"wait_ms": 500},
 {"set": "eta=1.6"}, {"report": "$method scale $scale: eta edit"},
 {"set": "eta=1.55"}, {"report": "$method scale $scale: eta edit again"},
 {"orbit": [10, 0]}, {"report": "$method scale $scale: orbit"},
 {"exposure": 1.0}, {"report": "$method scale $scale: exposure edit"},
 {"paint": [[700, 300], [740, 330], [780, 360], [820, 390], [860, 420], [900, 450]], "radius": 12,
  "sigma_a_scale": [0.25, 0.3, 0.4]}, {"report": "$method scale $scale: stroke"}]
JSON
    xvfb-run -a -s "-screen 0 1280x800x24" "$root/build/bin/hairshade" edit --scene "$root/data/scenes/default.json" \
      --set render.error_budget=0 \
      --script "$work/script.json" --size 1280x800 --viewport-scale "$scale" 2>&1 |
      grep -E '^report' | sed -E 's/^report //' || echo "$method scale $scale: the editor failed"
  done
done
