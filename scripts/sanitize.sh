#!/usr/bin/env bash
# The sanitizer stage of the test suite (docs/reliability.md), run by scripts/test.sh after ctest:
#  1. build-fuzz/: clang with AddressSanitizer + UndefinedBehaviorSanitizer (and libFuzzer coverage) on
#     every library; the unit tests run there (not the package test, which rebuilds the project, nor the
#     ICP-instantiating ones), then every fuzz harness over its seed corpus for FUZZ_SECONDS each
#     (default 30; scripts/fuzz.sh).
#  2. build-tsan/: clang with ThreadSanitizer; only the concurrency test (one matcher per thread).
# Any sanitizer report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds="${FUZZ_SECONDS:-30}"
jobs="$(nproc)"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
configure() {  # configure DIR EXTRA_ARGS...
  local dir="$1"
  shift
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
    -DPOLARSCAN_BUILD_BENCHMARKS=OFF "${launcher[@]}" "$@"
}

start=$(date +%s)
configure build-fuzz -DPOLARSCAN_BUILD_FUZZERS=ON
# The unit tests of every library, without the ones that instantiate PCL's ICP again (slow to build under
# ASan; the fuzz harness method_runner drives ICP, NDT and PSM through the evaluation's pipelines).
unit_tests=(test_common test_simulation test_registration_stages test_registration_matching test_filters
            test_filters_psm test_robust test_concurrent_matching test_io test_evaluation_method
            test_evaluation_metrics test_evaluation_datasets test_io_rosbag test_correlative test_pointline)
fuzzers=(fuzz_rosbag_seeds)  # the seed bags, written at build time
for f in test/fuzz/fuzz_*.cpp; do fuzzers+=("$(basename "$f" .cpp)"); done
cmake --build build-fuzz -j "$jobs" --target "${unit_tests[@]}" "${fuzzers[@]}"
echo "sanitize: ASan+UBSan build took $(( $(date +%s) - start )) s"
# PCL, VTK and Boost keep allocations alive until exit: leak reports would be theirs, not ours.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
for t in "${unit_tests[@]}"; do
  exe="$(find build-fuzz/test -type f -name "$t" -perm -u+x | head -n 1)"
  echo "sanitize: $t"
  "$exe" --gtest_brief=1
done
echo "sanitize: unit tests under ASan+UBSan done at $(( $(date +%s) - start )) s"
# A fixed seed: the smoke replays every seed and finding, then explores the same inputs on every run (the
# campaign, scripts/fuzz.sh without a seed, is where new inputs are searched for).
FUZZ_SEED="${FUZZ_SEED:-1}" bash scripts/fuzz.sh "$fuzz_seconds" build-fuzz
echo "sanitize: fuzz smoke done at $(( $(date +%s) - start )) s"

start=$(date +%s)
configure build-tsan -DPOLARSCAN_SANITIZERS=thread
cmake --build build-tsan -j "$jobs" --target test_concurrent_matching
echo "sanitize: TSan build took $(( $(date +%s) - start )) s"
TSAN_OPTIONS="halt_on_error=1" build-tsan/test/robust/test_concurrent_matching
echo "sanitize: all stages passed"
