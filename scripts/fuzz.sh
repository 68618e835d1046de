#!/usr/bin/env bash
# Runs every libFuzzer harness of test/fuzz for SECONDS each (default 30), one process at a time, over its
# seed corpus (test/fuzz/corpus/<harness>, plus seeds generated at build time). New inputs go to
# BUILD/fuzz/corpus/<harness> (the repository's seeds are never modified), crashes to BUILD/fuzz/artifacts.
# Prints one line per harness (executions, new inputs, result) and fails if any harness found a crash.
#   scripts/fuzz.sh [SECONDS] [BUILD]      BUILD: a build configured with -DPOLARSCAN_BUILD_FUZZERS=ON
#                                          (default build-fuzz, as scripts/sanitize.sh makes it)
#   FUZZ_RUNS=1000000 scripts/fuzz.sh 0    a fixed number of executions per harness instead of a time
#                                          (with SECONDS > 0 too: whichever comes first)
#   FUZZ_ONLY="scan_pcd relations" ...     only these harnesses
#   FUZZ_MAX_LEN=1024 ...                  longest input libFuzzer makes (default: the largest seed)
#   FUZZ_SEED=1 ...                        libFuzzer's random seed (default: a new one each run); the CI
#                                          smoke fixes it, so that it explores the same inputs every time
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
build="${2:-build-fuzz}"
runs="${FUZZ_RUNS:--1}"
dir="$build/test/fuzz"
[ -d "$dir" ] || { echo "fuzz.sh: no $dir: configure $build with -DPOLARSCAN_BUILD_FUZZERS=ON (scripts/sanitize.sh)" >&2; exit 2; }
work="$build/fuzz"
mkdir -p "$work/artifacts" "$work/logs"
failed=0
printf '%-28s %12s %8s %s\n' harness executions seconds result
for exe in "$dir"/fuzz_*; do
  [ -x "$exe" ] && [ -f "$exe" ] || continue
  name="$(basename "$exe")"
  harness="${name#fuzz_}"
  if [ -n "${FUZZ_ONLY:-}" ] && [[ " $FUZZ_ONLY " != *" $harness "* ]]; then continue; fi
  corpus="$work/corpus/$harness"
  mkdir -p "$corpus"
  seeds=()
  for s in "test/fuzz/corpus/$harness" "$dir/corpus/$harness"; do [ -d "$s" ] && seeds+=("$s"); done
  log="$work/logs/$harness.log"
  limit=(-max_total_time="$seconds")
  [ "$runs" -ge 0 ] && limit=(-runs="$runs") && [ "$seconds" -gt 0 ] && limit+=(-max_total_time="$seconds")
  [ -n "${FUZZ_MAX_LEN:-}" ] && limit+=(-max_len="$FUZZ_MAX_LEN")
  [ -n "${FUZZ_SEED:-}" ] && limit+=(-seed="$FUZZ_SEED")
  start=$(date +%s)
  set +e
  "$exe" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/$harness-" "$corpus" "${seeds[@]}" >"$log" 2>&1
  status=$?
  set -e
  elapsed=$(( $(date +%s) - start ))
  executions="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
  if [ "$status" -eq 0 ]; then
    result="ok"
  else
    result="FAILED (exit $status, see $log)"
    failed=1
  fi
  printf '%-28s %12s %8s %s\n' "$harness" "${executions:-?}" "$elapsed" "$result"
done
exit "$failed"
