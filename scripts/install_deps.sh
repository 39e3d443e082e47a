#!/usr/bin/env bash
# Installs the Debian bookworm packages hairshade builds and tests with (DESIGN §2); idempotent, needs root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libglm-dev nlohmann-json3-dev libcli11-dev libboost-dev
  libgtest-dev libbenchmark-dev glslang-tools
  libopenimageio-dev libopenexr-dev libceres-dev libtinyobjloader-dev
  libegl-dev libegl1-mesa-dev libgl1-mesa-dri libosmesa6-dev python3-glad
  libglfw3-dev libimgui-dev libstb-dev xvfb xauth
  libembree-dev
  python3 python3-dev pybind11-dev python3-numpy python3-pytest python3-distributed python3-tqdm # app/python, tests/python
)
# The report scripts (not the tests) also plot with matplotlib and read images with OpenImageIO's module.
if [[ "${HAIRSHADE_REPORT_DEPS:-0}" == 1 ]]; then
  packages+=(python3 python3-numpy python3-matplotlib python3-openimageio)
fi
# scripts/lint.sh (not the tests) formats and tidies with clang's tools.
if [[ "${HAIRSHADE_LINT_DEPS:-0}" == 1 ]]; then
  packages+=(clang-format clang-tidy)
fi
# scripts/fuzz.sh (not the tests; the suite replays the fuzz corpora without it) builds with clang's libFuzzer.
if [[ "${HAIRSHADE_FUZZ_DEPS:-0}" == 1 ]]; then
  packages+=(clang-14 libfuzzer-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if (( ${#missing[@]} == 0 )); then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null; then SUDO=sudo; else
    echo "install_deps: missing packages (${missing[*]}) and not root; run as root" >&2; exit 2
  fi
else
  SUDO=
fi
echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
