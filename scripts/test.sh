#!/usr/bin/env bash
# Installs, builds and runs the whole test suite with ctest (three to five minutes on 2 cores; a build from scratch about six).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
# the eight Blender maps for the tests on real environment maps (a 31 MB package download, once)
"$root/scripts/extract_blender_hdris.sh" ||
    echo "test.sh: warning: the Blender maps could not be extracted; the tests that need them will skip" >&2
cd "$root/build"
ctest --output-on-failure --parallel "$(nproc)" --timeout 600
