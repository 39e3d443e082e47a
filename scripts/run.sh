#!/usr/bin/env bash
# The main job: installs, builds, then renders the bundled default scene headless (EGL, else OSMesa) to
# build/renders/default.png and says where it is (the editor, for machines with a display, comes later).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
mkdir -p "$root/build/renders"
echo
echo "hairshade render --scene data/scenes/default.json --out build/renders/default.png"
"$root/build/bin/hairshade" render --scene "$root/data/scenes/default.json" --out "$root/build/renders/default.png"
