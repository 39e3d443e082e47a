#!/usr/bin/env bash
# Builds the libFuzzer targets (the fuzz preset: clang-14, ASan + UBSan, build-fuzz/) and runs each for SECONDS,
# printing the executions of each target and their sum. Usage: scripts/fuzz.sh SECONDS [TARGET ...]
# (targets: hair_file data_file scene eval preset script lights env_map; default all). Each run starts from
# the committed seeds (tests/fuzz/corpus/<target>/) plus what earlier runs kept in build-fuzz/corpus/<target>/;
# a crash stops that target and leaves its input in build-fuzz/artifacts/<target>/ (add it to the committed
# corpus as crash_<what> once fixed: the suite's FuzzReplay tests replay it). Needs clang-14 and
# libfuzzer-14-dev (HAIRSHADE_FUZZ_DEPS=1 scripts/install_deps.sh). Runs under nice -n 19.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:?usage: scripts/fuzz.sh SECONDS [TARGET ...]}"
shift
targets=("$@")
(( ${#targets[@]} )) || targets=(hair_file data_file scene eval preset script lights env_map)
build="$root/build-fuzz"

cd "$root"
[[ -f "$build/build.ninja" ]] || nice -n 19 cmake --preset fuzz >/dev/null
nice -n 19 ninja -C "$build" -j2 fuzz_targets >/dev/null

total=0
found=0
printf '%-10s %12s %10s %8s %s\n' target executions exec/s corpus result
for t in "${targets[@]}"; do
  work="$build/corpus/$t"
  artifacts="$build/artifacts/$t/"
  mkdir -p "$work" "$artifacts"
  max_len=4096
  [[ "$t" == env_map ]] && max_len=16388 # up to 32 x 32 RGBA texels
  log="$build/fuzz_$t.log"
  set +e
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 nice -n 19 "$build/bin/fuzz_$t" \
    -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -dict="$root/tests/fuzz/json.dict" -artifact_prefix="$artifacts" "$work" "$root/tests/fuzz/corpus/$t" \
    >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  size=$(find "$work" -type f | wc -l)
  result="clean"
  if (( rc != 0 )); then
    result="FAILED (rc $rc): $(grep -m1 -E 'ERROR|runtime error|not an InputError|broke a promise|Test unit written' "$log" || true) — see $log"
    found=$((found + 1))
  fi
  printf '%-10s %12s %10s %8s %s\n' "$t" "$execs" "$rate" "$size" "$result"
  total=$((total + ${execs:-0}))
done
echo "total executions: $total"
(( found == 0 ))
