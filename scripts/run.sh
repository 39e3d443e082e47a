#!/usr/bin/env bash
# The main job: installs and builds, then opens the editor on the bundled default scene when there is a
# display (DISPLAY or WAYLAND_DISPLAY); without one (CI, a server) renders that scene headless (EGL, else
# OSMesa) to build/renders/default.png and says where it is.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
if [[ -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ]]; then
  echo
  echo "hairshade edit --scene data/scenes/default.json"
  status=0
  "$root/build/bin/hairshade" edit --scene "$root/data/scenes/default.json" || status=$?
  # 2: no window could be opened on this display (the message says why); anything else is the editor's
  if [[ $status -ne 2 ]]; then exit $status; fi
  echo "the editor could not open a window; rendering headless instead"
else
  echo
  echo "no display: the editor needs one; rendering headless instead"
fi
mkdir -p "$root/build/renders"
echo "hairshade render --scene data/scenes/default.json --out build/renders/default.png"
"$root/build/bin/hairshade" render --scene "$root/data/scenes/default.json" --out "$root/build/renders/default.png"
