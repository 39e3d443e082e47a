#!/usr/bin/env bash
# Builds the asan preset (gcc, AddressSanitizer + UndefinedBehaviorSanitizer: build-asan/) and runs the whole
# suite under it, stopping at the first report. Mesa and the other libraries are not instrumented; their
# leaks are suppressed in tests/sanitizers/lsan.supp (each with its reason); UBSan has no suppression.
# Usage: scripts/test_sanitized.sh [ctest arguments, e.g. -R Name]. Runs under nice -n 19, -j2.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
[[ -f build-asan/build.ninja ]] || nice -n 19 cmake --preset asan >/dev/null
nice -n 19 ninja -C build-asan -j2
supp="$root/tests/sanitizers"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
start=$(date +%s)
cd build-asan
set +e
nice -n 19 ctest --output-on-failure --parallel 2 --timeout 1800 "$@"
rc=$?
set -e
echo "test_sanitized: ctest finished with $rc after $(( $(date +%s) - start )) s"
exit $rc
