#!/usr/bin/env bash
# The main job: installs, builds, then runs the headless demonstration of the engine, a table of the
# exact model and of Xu's approximation against the brute-force reference (the editor comes later).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
echo
echo "hairshade eval --format table < data/eval/demo_queries.json"
"$root/build/bin/hairshade" eval --format table < "$root/data/eval/demo_queries.json"
