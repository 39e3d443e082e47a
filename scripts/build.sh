#!/usr/bin/env bash
# Installs the dependencies and builds hairshade into build/ (executables in build/bin/) with a CMake preset
# (CMakePresets.json): release, or ci (warnings as errors) when CI=true; HAIRSHADE_PRESET overrides.
# ccache is used when it is installed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
preset=release
[[ "${CI:-}" == true ]] && preset=ci
preset="${HAIRSHADE_PRESET:-$preset}"
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cd "$root"
cmake --preset "$preset" "${launcher[@]}"
cmake --build --preset "$preset" --parallel "$(nproc)"
