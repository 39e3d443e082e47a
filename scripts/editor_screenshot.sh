#!/usr/bin/env bash
# The README's editor screenshot: the editor on the default scene under Xvfb, two paint strokes by
# scripts/editor_screenshot.json, the whole window (panel included) written to scripts/reports/editor.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${HAIRSHADE_BIN:-$root/build/bin/hairshade}" # HAIRSHADE_BIN: another build's binary
[[ -x "$bin" ]] || "$root/scripts/build.sh"
command -v xvfb-run >/dev/null || { echo "editor_screenshot: needs xvfb-run (scripts/install_deps.sh)" >&2; exit 2; }
xvfb-run -a -s "-screen 0 1400x900x24" "$bin" edit --scene "$root/data/scenes/default.json" \
    --script "$root/scripts/editor_screenshot.json" --size 1280x800 --viewport-scale 0.5
echo "wrote $root/scripts/reports/editor.png"
