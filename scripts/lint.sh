#!/usr/bin/env bash
# Checks the C++ against .clang-format (no file changed) and runs .clang-tidy's checks over engine/ and app/
# with build/compile_commands.json (configure first: scripts/build.sh). Needs clang-format and clang-tidy
# (HAIRSHADE_LINT_DEPS=1 scripts/install_deps.sh). Exit 1 when either finds something. Takes a few minutes.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
for tool in clang-format clang-tidy; do
  command -v "$tool" >/dev/null || { echo "lint.sh: $tool is missing (HAIRSHADE_LINT_DEPS=1 scripts/install_deps.sh)" >&2; exit 2; }
done
[[ -f build/compile_commands.json ]] || { echo "lint.sh: no build/compile_commands.json; run scripts/build.sh first" >&2; exit 2; }
status=0
echo "lint.sh: clang-format"
git ls-files '*.cpp' '*.h' | xargs clang-format --dry-run -Werror || status=1
echo "lint.sh: clang-tidy ($(nproc) at a time)"
git ls-files 'engine/*.cpp' 'app/*.cpp' |
  xargs -P "$(nproc)" -n 4 clang-tidy -p build --quiet 2>/dev/null | grep -E "warning:|error:" && status=1
exit $status
