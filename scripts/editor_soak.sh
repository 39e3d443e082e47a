#!/usr/bin/env bash
# A seeded random editor session under Xvfb for MINUTES (slider edits, strokes, undo and redo, presets, refits,
# hair and map changes, method and view switches, resizes): fails if the window stops answering or memory or GL
# objects grow without bound. Usage: scripts/editor_soak.sh MINUTES [--seed N] [--json OUT].
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
command -v xvfb-run >/dev/null || { echo "editor_soak: needs xvfb-run (scripts/install_deps.sh)" >&2; exit 2; }
[[ $# -ge 1 ]] || { echo "usage: scripts/editor_soak.sh MINUTES [--seed N] [--json OUT]" >&2; exit 2; }
exec python3 "$root/scripts/editor_soak.py" "$@"
